#include "physics/riser_constraint.h"

#include <algorithm>
#include <cmath>

#include "physics/body_point.h"

namespace chutesim {

RiserConstraint::RiserConstraint(btRigidBody& a, const btVector3& pivot_a, btRigidBody& b,
                                 const btVector3& pivot_b, const RiserParams& params)
    : btTypedConstraint(D6_CONSTRAINT_TYPE, a, b),
      m_pivot_a(pivot_a),
      m_pivot_b(pivot_b),
      m_params(params) {}

RiserConstraint::RiserConstraint(const RiserConstraint& other, btRigidBody& a, btRigidBody& b)
    : btTypedConstraint(D6_CONSTRAINT_TYPE, a, b),
      m_pivot_a(other.m_pivot_a),
      m_pivot_b(other.m_pivot_b),
      m_params(other.m_params),
      m_axis(other.m_axis),
      m_ra(other.m_ra),
      m_rb(other.m_rb),
      m_length(other.m_length),
      m_tension(other.m_tension),
      m_impulse(other.m_impulse),
      m_twist(other.m_twist),
      m_twist_torque(other.m_twist_torque),
      m_twist_impulse(other.m_twist_impulse) {}

void RiserConstraint::prepare(btScalar h) {
  const btRigidBody& a = getRigidBodyA();
  const btRigidBody& b = getRigidBodyB();
  m_ra = a.getWorldTransform().getBasis() * m_pivot_a;
  m_rb = b.getWorldTransform().getBasis() * m_pivot_b;
  const btVector3 d = (b.getCenterOfMassPosition() + m_rb) - (a.getCenterOfMassPosition() + m_ra);
  m_length = d.length();
  m_tension = 0;
  m_impulse = 0;
  m_twist_torque = 0;
  m_twist_impulse = 0;
  if (m_length <= btScalar(1e-9)) return;  // coincident ends: no axis, and certainly slack
  m_axis = d / m_length;
  // The twist accumulates whether or not the riser is taut (a slack riser keeps its turns).
  const btScalar twist_rate = m_axis.dot(b.getAngularVelocity() - a.getAngularVelocity());
  m_twist += h * twist_rate;

  const btVector3 dv = (b.getLinearVelocity() + b.getAngularVelocity().cross(m_rb)) -
                       (a.getLinearVelocity() + a.getAngularVelocity().cross(m_ra));
  const btScalar stretch = m_length - m_params.length_m;
  const btScalar stretch_rate = m_axis.dot(dv);
  // Second derivative of |d| = n . d'' + |d'_perp|^2 / |d|: the axial part of the relative
  // acceleration plus the geometric term of a swinging riser.
  const btVector3 dv_perp = dv - m_axis * stretch_rate;
  const btScalar a_ext = m_axis.dot(pointAcceleration(b, m_rb) - pointAcceleration(a, m_ra)) +
                         dv_perp.length2() / m_length;
  const btScalar w = inverseMassAlong(a, m_ra, m_axis) + inverseMassAlong(b, m_rb, m_axis);
  const btScalar k = m_params.stiffness_Npm;
  const btScalar kc = k * h + m_params.damping_Nspm;
  const btScalar tension = (k * stretch + kc * (stretch_rate + h * a_ext)) / (1 + kc * h * w);
  m_tension = std::max<btScalar>(tension, 0);
  m_impulse = m_tension * h;

  const btScalar kt = m_tension * m_params.twist_arm_m;
  if (kt > 0) {
    const btScalar wt = m_axis.dot(a.getInvInertiaTensorWorld() * m_axis) + m_axis.dot(b.getInvInertiaTensorWorld() * m_axis);
    m_twist_torque = kt * (m_twist + h * twist_rate) / (1 + kt * h * h * wt);
    m_twist_impulse = m_twist_torque * h;
  }
}

void RiserConstraint::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = (m_impulse > 0 ? 1 : 0) + (m_twist_impulse != 0 ? 1 : 0);
  info->nub = 0;
}

namespace {
// One constraint row whose impulse is pinned to `impulse` by its limits.
void pinnedRow(btTypedConstraint::btConstraintInfo2* info, int row, const btVector3& lin_a, const btVector3& ang_a,
               const btVector3& lin_b, const btVector3& ang_b, btScalar impulse) {
  const int o = row * info->rowskip;
  for (int i = 0; i < 3; ++i) {
    info->m_J1linearAxis[o + i] = lin_a[i];
    info->m_J1angularAxis[o + i] = ang_a[i];
    if (info->m_J2linearAxis) info->m_J2linearAxis[o + i] = lin_b[i];
    if (info->m_J2angularAxis) info->m_J2angularAxis[o + i] = ang_b[i];
  }
  info->m_constraintError[row * info->rowskip] = 0;
  info->cfm[row * info->rowskip] = 0;
  info->m_lowerLimit[row * info->rowskip] = impulse;
  info->m_upperLimit[row * info->rowskip] = impulse;
}
}  // namespace

void RiserConstraint::getInfo2(btConstraintInfo2* info) {
  int row = 0;
  // Tension: the impulse pulls A toward B and B toward A along the riser axis.
  if (m_impulse > 0) {
    pinnedRow(info, row++, m_axis, m_ra.cross(m_axis), -m_axis, -m_rb.cross(m_axis), m_impulse);
  }
  // Twist: equal and opposite torques about the axis, turning A toward B's rotation.
  if (m_twist_impulse != 0) {
    const btVector3 zero(0, 0, 0);
    pinnedRow(info, row++, zero, m_axis, zero, -m_axis, m_twist_impulse);
  }
}

RiserState RiserConstraint::state() const {
  RiserState s;
  s.tension_N = m_tension;
  s.taut = m_tension > 0;
  s.twist_rad = m_twist;
  s.twist_torque_Nm = m_twist_torque;
  const btRigidBody& a = getRigidBodyA();
  const btRigidBody& b = getRigidBodyB();
  const btVector3 pa = a.getCenterOfMassPosition() + a.getWorldTransform().getBasis() * m_pivot_a;
  const btVector3 pb = b.getCenterOfMassPosition() + b.getWorldTransform().getBasis() * m_pivot_b;
  s.end_a_m = Vec3(pa.x(), pa.y(), pa.z());
  s.end_b_m = Vec3(pb.x(), pb.y(), pb.z());
  s.length_m = (s.end_b_m - s.end_a_m).norm();
  return s;
}

}  // namespace chutesim
