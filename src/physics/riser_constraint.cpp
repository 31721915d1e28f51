#include "physics/riser_constraint.h"

#include <algorithm>
#include <cmath>

#include "physics/body_point.h"
#include "physics/snatch_timing.h"

namespace chutesim {

RiserConstraint::RiserConstraint(btRigidBody& a, const btVector3& pivot_a, btRigidBody& b,
                                 const btVector3& pivot_b, const RiserParams& params)
    : m_a(&a),
      m_b(&b),
      m_pivot_a(pivot_a),
      m_pivot_b(pivot_b),
      m_params(params) {}

RiserConstraint::RiserConstraint(const RiserConstraint& other, btRigidBody& a, btRigidBody& b)
    : m_a(&a),
      m_b(&b),
      m_pivot_a(other.m_pivot_a),
      m_pivot_b(other.m_pivot_b),
      m_params(other.m_params),
      m_axis(other.m_axis),
      m_ra(other.m_ra),
      m_rb(other.m_rb),
      m_length(other.m_length),
      m_tension(other.m_tension),
      m_twist(other.m_twist),
      m_twist_torque(other.m_twist_torque),
      m_snatch_left_s(other.m_snatch_left_s),
      m_tau_s(other.m_tau_s) {}

// From end A to end B, world axes, with the ends' lever arms.
btVector3 RiserConstraint::separation(btVector3& ra, btVector3& rb) const {
  const btRigidBody& a = bodyA();
  const btRigidBody& b = bodyB();
  ra = a.getWorldTransform().getBasis() * m_pivot_a;
  rb = b.getWorldTransform().getBasis() * m_pivot_b;
  return (b.getCenterOfMassPosition() + rb) - (a.getCenterOfMassPosition() + ra);
}

// The riser's axial geometry and motion now, with the forces applied so far.
RiserConstraint::Axial RiserConstraint::axial() const {
  const btRigidBody& a = bodyA();
  const btRigidBody& b = bodyB();
  Axial x;
  const btVector3 d = separation(x.ra, x.rb);
  x.length = d.length();
  if (x.length <= btScalar(1e-9)) return x;  // coincident ends: no axis, and certainly slack
  x.axis = d / x.length;
  x.dv = (b.getLinearVelocity() + b.getAngularVelocity().cross(x.rb)) -
         (a.getLinearVelocity() + a.getAngularVelocity().cross(x.ra));
  x.stretch = x.length - m_params.length_m;
  x.stretch_rate = x.axis.dot(x.dv);
  // Second derivative of |d| = n . d'' + |d'_perp|^2 / |d|: the axial part of the relative
  // acceleration plus the geometric term of a swinging riser.
  const btVector3 dv_perp = x.dv - x.axis * x.stretch_rate;
  x.a_ext = x.axis.dot(pointAcceleration(b, x.rb) - pointAcceleration(a, x.ra)) + dv_perp.length2() / x.length;
  x.w = inverseMassAlong(a, x.ra, x.axis) + inverseMassAlong(b, x.rb, x.axis);
  x.valid = true;
  return x;
}

btScalar RiserConstraint::stepWanted(btScalar h) const {
  btScalar tau = m_snatch_left_s > 0 ? m_tau_s : 0;
  if (tau == 0) {
    // Only a slack riser can snatch: the length alone says so for most risers, most steps.
    btVector3 ra, rb;
    if (separation(ra, rb).length() >= m_params.length_m) return h;
    const Axial x = axial();
    // A slack riser that reaches its length within this step.
    if (!x.valid || x.stretch >= 0 || x.stretch + h * (x.stretch_rate + h * x.a_ext) <= 0) return h;
    tau = snatch::timeConstant(m_params, x.w);
  }
  return std::min(h, tau / snatch::kSubstepsPerTimeConstant);
}

void RiserConstraint::prepare(btScalar h) {
  const btRigidBody& a = bodyA();
  const btRigidBody& b = bodyB();
  const Axial x = axial();
  m_ra = x.ra;
  m_rb = x.rb;
  m_length = x.length;
  m_tension = 0;
  m_twist_torque = 0;
  m_snatch_left_s = std::max<btScalar>(m_snatch_left_s - h, 0);
  if (!x.valid) return;
  m_axis = x.axis;
  // The twist accumulates whether or not the riser is taut (a slack riser keeps its turns).
  const btScalar twist_rate = m_axis.dot(b.getAngularVelocity() - a.getAngularVelocity());
  m_twist += h * twist_rate;

  // Tension only, on the end-of-step stretch (riser_constraint.h).
  const btScalar free_stretch = x.stretch + h * (x.stretch_rate + h * x.a_ext);
  if (free_stretch <= 0) return;
  if (x.stretch < 0) {
    // Line stretch within this step: the snatch is flown on fine steps from here.
    m_tau_s = snatch::timeConstant(m_params, x.w);
    m_snatch_left_s = snatch::kTimeConstants * m_tau_s;
  }
  const btScalar k = m_params.stiffness_Npm;
  const btScalar kc = k * h + m_params.damping_Nspm;
  const btScalar tension = (k * x.stretch + kc * (x.stretch_rate + h * x.a_ext)) / (1 + kc * h * x.w);
  if (tension <= 0) return;
  m_tension = x.w > 0 ? std::min(tension, free_stretch / (h * h * x.w)) : tension;

  const btScalar kt = m_tension * m_params.twist_arm_m;
  if (kt > 0) {
    const btScalar wt = m_axis.dot(a.getInvInertiaTensorWorld() * m_axis) + m_axis.dot(b.getInvInertiaTensorWorld() * m_axis);
    m_twist_torque = kt * (m_twist + h * twist_rate) / (1 + kt * h * h * wt);
  }
}

// Tension: A pulled toward B and B toward A along the axis, at the ends; twist: equal and opposite
// torques about the axis, turning A toward B's rotation.
void RiserConstraint::applyForces() {
  if (m_tension > 0) {
    m_a->applyForce(m_axis * m_tension, m_ra);
    m_b->applyForce(-m_axis * m_tension, m_rb);
  }
  if (m_twist_torque != 0) {
    m_a->applyTorque(m_axis * m_twist_torque);
    m_b->applyTorque(-m_axis * m_twist_torque);
  }
}

btVector3 RiserConstraint::endB() const {
  const btRigidBody& b = bodyB();
  return b.getCenterOfMassPosition() + b.getWorldTransform().getBasis() * m_pivot_b;
}

RiserState RiserConstraint::state() const {
  RiserState s;
  s.tension_N = m_tension;
  s.taut = m_tension > 0;
  s.twist_rad = m_twist;
  s.twist_torque_Nm = m_twist_torque;
  const btRigidBody& a = bodyA();
  const btVector3 pa = a.getCenterOfMassPosition() + a.getWorldTransform().getBasis() * m_pivot_a;
  const btVector3 pb = endB();
  s.end_a_m = Vec3(pa.x(), pa.y(), pa.z());
  s.end_b_m = Vec3(pb.x(), pb.y(), pb.z());
  s.length_m = (s.end_b_m - s.end_a_m).norm();
  return s;
}

}  // namespace chutesim
