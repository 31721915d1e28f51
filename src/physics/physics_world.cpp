#include "physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/body_point.h"
#include "physics/riser_constraint.h"
#include "physics/riser_line.h"

namespace chutesim {
namespace {

btVector3 toBt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 fromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion toBt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Quat fromBt(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
Mat3 fromBt(const btMatrix3x3& m) {
  Mat3 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m[i][j];
  }
  return out;
}

// Bullet wants a diagonal inertia in the body's own frame, so a body with products of inertia is
// simulated in its principal frame: q_bullet = q_body * q_principal. A diagonal inertia keeps the
// identity exactly, so the common case carries no round-off.
struct PrincipalAxes {
  Quat rotation = Quat::Identity();  // principal axes -> body axes
  Vec3 moments = Vec3::Ones();
};

PrincipalAxes principalAxes(const Mat3& inertia) {
  PrincipalAxes out;
  const bool diagonal = inertia(0, 1) == 0 && inertia(0, 2) == 0 && inertia(1, 2) == 0 &&
                        inertia(1, 0) == 0 && inertia(2, 0) == 0 && inertia(2, 1) == 0;
  if (diagonal) {
    out.moments = inertia.diagonal();
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
  Mat3 axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  out.rotation = Quat(axes);
  out.moments = solver.eigenvalues();
  return out;
}

// Bullet's discrete world without the three stages that do nothing here: collision detection, since
// no body collides (group and mask 0); the prediction of unconstrained motion, which applies a zero
// damping (a factor pow(1, h) = 1) and writes a predicted transform that only continuous collision
// detection and motion states read, neither used here, and that integrateTransforms() overwrites;
// and the predictive contacts of continuous collision detection (issue 19: 7 % of a campaign's
// step), which predict every body's transform only to compare its motion with a CCD threshold that
// is 0 here (no sweep, no manifold) and reset a hit fraction that nothing else changes from 1.
// Results are bit-identical.
// Risers that collide with the capsule must bring collision detection back for their shapes, and
// then the world copy of a shared ride must be checked again: contact manifolds carry state.
class RiserWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void performDiscreteCollisionDetection() override {}

 protected:
  void predictUnconstraintMotion(btScalar) override {}
  void createPredictiveContacts(btScalar) override {}
};

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms (some MB,
// cleared on allocation); no body collides here, and a campaign builds a world per ride and branch,
// so the pools are kept minimal (Bullet falls back to the heap should they ever fill).
btDefaultCollisionConstructionInfo smallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 1;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 1;
  return info;
}

}  // namespace

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration collision_config{smallPools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  RiserWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btEmptyShape shape;
  double gravity = kStandardGravity;

  struct Body {
    std::unique_ptr<btRigidBody> rigid;
    PrincipalAxes axes;
    // The mass properties exactly as last given to Bullet, which keeps only their inverses: a copy
    // rebuilt from these gets the same inverses bit for bit (1/(1/m) need not be m).
    double mass_kg = 0;
    btVector3 moments{0, 0, 0};
    // The mass gravity acts on: the body's own, without the apparent mass of the air a canopy
    // carries, which is inertia and never weight.
    double weight_mass_kg = 0;
  };
  std::vector<Body> bodies;
  struct Riser {
    std::unique_ptr<RiserConstraint> constraint;  // a two-point riser, or
    std::unique_ptr<RiserLine> line;              // a line, stepped by step() between its ends
    int body_a = -1, body_b = -1;                 // either kind's bodies
    btVector3 pivot_a{0, 0, 0}, pivot_b{0, 0, 0};  // its ends, principal frames, from the CGs (a bridle moves a's)
    bool active = false;
    double step_peak_N = 0;  // the largest tension over the last step's substeps
    double break_load_N = 0;  // > 0: breaks when its tension reaches this (setBreakLoad)
    bool broken = false;
    std::shared_ptr<const Bridle> bridle;  // end A's legs, body A's principal frame (setBridle)
    double tension() const { return constraint ? constraint->tension() : line->state().tension_N; }  // N, last substep
  };
  std::vector<Riser> risers;
  std::vector<std::pair<btVector3, btVector3>> held_forces;  // per body, over a step's substeps
  struct Shape {
    std::shared_ptr<const ContactShape> shape;
    int body = -1;
    btVector3 origin{0, 0, 0};  // the shape frame's origin, principal frame
  };
  std::vector<Shape> shapes;
  std::vector<PlacedShape> placed;  // this step's
  LineAir air;

  LineEnd lineEnd(int body, const btVector3& pivot) const {
    const btRigidBody& rb = *at(body).rigid;
    const btVector3 r = rb.getWorldTransform().getBasis() * pivot;
    LineEnd e;
    e.position_m = fromBt(rb.getCenterOfMassPosition() + r);
    e.velocity_mps = fromBt(rb.getLinearVelocity() + rb.getAngularVelocity().cross(r));
    e.acceleration_mps2 = fromBt(pointAcceleration(rb, r));
    e.point_inverse_mass = fromBt(pointInverseMass(rb, r));
    e.omega_radps = fromBt(rb.getAngularVelocity());
    e.inverse_inertia = fromBt(rb.getInvInertiaTensorWorld());
    return e;
  }
  void placeShapes();
  void stepLines(double h);

  Body& at(int handle) {
    if (handle < 0 || handle >= static_cast<int>(bodies.size())) throw std::out_of_range("body handle");
    return bodies[static_cast<size_t>(handle)];
  }
  const Body& at(int handle) const { return const_cast<Impl*>(this)->at(handle); }
};

PhysicsWorld::PhysicsWorld(double gravity_mps2) : m_impl(std::make_unique<Impl>()) {
  m_impl->gravity = gravity_mps2;
  // Gravity is applied by step() as a force, so that the risers' implicit solve sees it.
  m_impl->world.setGravity(btVector3(0, 0, 0));
  // Every constraint row has its impulse pinned by its limits, so one iteration solves them exactly.
  m_impl->world.getSolverInfo().m_numIterations = 1;
}

// Rebuilt body by body in handle order from the mass properties as given and the exact transforms
// and velocities; the risers are added in the order of the original world's constraint array
// (removals reorder it, and the solver and the island union-find follow that order), so the copy's
// steps repeat the original's arithmetic. Between steps Bullet keeps no other state that a step
// reads: forces are cleared by each step, joint rows are not warm-started, and the solver's order
// is not randomised.
PhysicsWorld::PhysicsWorld(const PhysicsWorld& other) : PhysicsWorld(other.m_impl->gravity) {
  for (const Impl::Body& from : other.m_impl->bodies) {
    const btRigidBody& src = *from.rigid;
    Impl::Body body;
    body.axes = from.axes;
    body.mass_kg = from.mass_kg;
    body.moments = from.moments;
    body.weight_mass_kg = from.weight_mass_kg;
    btRigidBody::btRigidBodyConstructionInfo info(from.mass_kg, nullptr, &m_impl->shape, from.moments);
    info.m_startWorldTransform = src.getWorldTransform();
    info.m_linearDamping = 0;
    info.m_angularDamping = 0;
    info.m_friction = 0;
    body.rigid = std::make_unique<btRigidBody>(info);
    btRigidBody& rb = *body.rigid;
    rb.setLinearVelocity(src.getLinearVelocity());
    rb.setAngularVelocity(src.getAngularVelocity());
    rb.setFlags(src.getFlags());
    rb.setActivationState(DISABLE_DEACTIVATION);
    m_impl->world.addRigidBody(&rb, 0, 0);
    rb.setGravity(btVector3(0, 0, 0));
    m_impl->bodies.push_back(std::move(body));
  }
  for (const Impl::Riser& from : other.m_impl->risers) {
    Impl::Riser riser;
    if (from.line) {
      riser.line = std::make_unique<RiserLine>(*from.line);
    } else {
      riser.constraint = std::make_unique<RiserConstraint>(*from.constraint, *m_impl->at(from.body_a).rigid,
                                                           *m_impl->at(from.body_b).rigid);
    }
    riser.body_a = from.body_a;
    riser.body_b = from.body_b;
    riser.pivot_a = from.pivot_a;
    riser.pivot_b = from.pivot_b;
    riser.active = from.active;
    riser.step_peak_N = from.step_peak_N;
    riser.break_load_N = from.break_load_N;
    riser.broken = from.broken;
    riser.bridle = from.bridle;
    m_impl->risers.push_back(std::move(riser));
  }
  // Lines and shapes hold only state this project owns (no Bullet contact manifold): a value copy
  // steps on bit for bit.
  m_impl->shapes = other.m_impl->shapes;
  m_impl->air = other.m_impl->air;
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& b : m_impl->bodies) m_impl->world.removeRigidBody(b.rigid.get());
}

int PhysicsWorld::addBody(const BodyDesc& desc) {
  Impl::Body body;
  body.axes = principalAxes(desc.inertia_kgm2);
  const Quat q_bt = desc.orientation * body.axes.rotation;
  btRigidBody::btRigidBodyConstructionInfo info(desc.mass_kg, nullptr, &m_impl->shape,
                                                toBt(body.axes.moments));
  info.m_startWorldTransform = btTransform(toBt(q_bt), toBt(desc.position_m));
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_friction = 0;
  body.mass_kg = desc.mass_kg;
  body.weight_mass_kg = desc.mass_kg;
  body.moments = toBt(body.axes.moments);
  body.rigid = std::make_unique<btRigidBody>(info);
  btRigidBody& rb = *body.rigid;
  rb.setLinearVelocity(toBt(desc.velocity_mps));
  rb.setAngularVelocity(toBt(desc.orientation * desc.omega_body_radps));
  // Gyroscopic terms are needed for the NESC tumbling-brick case (engine-notes.md). A body whose
  // principal moments are equal (a canopy's, a sphere's) has none: w x (I w) = I (w x w) = 0, and
  // Bullet's implicit update would only add its round-off (issue 19: 8 % of a campaign's step).
  const Vec3& m = body.axes.moments;
  const bool spherical = m.x() == m.y() && m.y() == m.z();
  rb.setFlags(spherical ? rb.getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY
                       : rb.getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  rb.setActivationState(DISABLE_DEACTIVATION);
  // No collision pairs: group 0 and mask 0 (riser contact comes with its own shapes).
  m_impl->world.addRigidBody(&rb, 0, 0);
  rb.setGravity(btVector3(0, 0, 0));
  m_impl->bodies.push_back(std::move(body));
  return static_cast<int>(m_impl->bodies.size()) - 1;
}

void PhysicsWorld::setMass(int handle, double mass_kg, const Mat3& inertia_kgm2, double weight_mass_kg) {
  Impl::Body& body = m_impl->at(handle);
  body.weight_mass_kg = weight_mass_kg;
  // Only the principal moments change; the principal axes stay those the body was built with. A body
  // built with a diagonal inertia (every canopy: principalAxes keeps the identity) needs no turning,
  // and the identity's products would give its diagonal exactly (sums of exact zeros), so skipping
  // them changes no bit; a canopy's mass changes every step it inflates (issue 19).
  const Quat& q = body.axes.rotation;
  const bool identity = q.w() == 1.0 && q.x() == 0.0 && q.y() == 0.0 && q.z() == 0.0;
  Vec3 moments = inertia_kgm2.diagonal();
  if (!identity) {
    const Mat3 r = q.toRotationMatrix();
    moments = (r.transpose() * inertia_kgm2 * r).diagonal();
  }
  body.mass_kg = mass_kg;
  body.moments = toBt(moments);
  body.rigid->setMassProps(mass_kg, body.moments);
  body.rigid->updateInertiaTensor();
}

int PhysicsWorld::addRiser(int body_a, const Vec3& r_a_body, int body_b, const Vec3& r_b_body,
                           const RiserParams& p) {
  Impl::Body& a = m_impl->at(body_a);
  Impl::Body& b = m_impl->at(body_b);
  const Vec3 pa = a.axes.rotation.conjugate() * r_a_body;
  const Vec3 pb = b.axes.rotation.conjugate() * r_b_body;
  Impl::Riser riser;
  riser.constraint = std::make_unique<RiserConstraint>(*a.rigid, toBt(pa), *b.rigid, toBt(pb), p);
  riser.body_a = body_a;
  riser.body_b = body_b;
  riser.pivot_a = toBt(pa);
  riser.pivot_b = toBt(pb);
  riser.active = true;
  m_impl->risers.push_back(std::move(riser));
  return static_cast<int>(m_impl->risers.size()) - 1;
}

int PhysicsWorld::addRiserLine(int body_a, const Vec3& r_a_body, int body_b, const Vec3& r_b_body,
                               const RiserLineParams& p) {
  Impl::Riser riser;
  riser.body_a = body_a;
  riser.body_b = body_b;
  riser.pivot_a = toBt(m_impl->at(body_a).axes.rotation.conjugate() * r_a_body);
  riser.pivot_b = toBt(m_impl->at(body_b).axes.rotation.conjugate() * r_b_body);
  riser.line = std::make_unique<RiserLine>(p, m_impl->lineEnd(body_a, riser.pivot_a), m_impl->lineEnd(body_b, riser.pivot_b));
  riser.active = true;
  m_impl->risers.push_back(std::move(riser));
  return static_cast<int>(m_impl->risers.size()) - 1;
}

void PhysicsWorld::setBridle(int handle, const std::vector<BridleLeg>& legs_body) {
  Impl::Riser& r = m_impl->risers.at(static_cast<size_t>(handle));
  const Impl::Body& body = m_impl->at(r.body_a);
  std::vector<BridleLeg> principal = legs_body;
  for (BridleLeg& leg : principal) leg.anchor_m = body.axes.rotation.conjugate() * leg.anchor_m;
  r.bridle = std::make_shared<const Bridle>(std::move(principal));
  placeConfluences();
}

// The riser's far end as seen from its confluence (a line's first node, a two-point riser's end B)
// in body A's principal frame, projected on the legs' reach (core/bridle.h). The confluence moves
// with the pull from one substep to the next and is held within a substep.
void PhysicsWorld::placeConfluences() {
  for (Impl::Riser& r : m_impl->risers) {
    if (!r.active || !r.bridle) continue;
    const btRigidBody& a = *m_impl->at(r.body_a).rigid;
    const btVector3 far = r.constraint ? r.constraint->endB() : toBt(r.line->firstNode());
    const btVector3 local = a.getWorldTransform().getBasis().transpose() * (far - a.getCenterOfMassPosition());
    const std::optional<Vec3> c = r.bridle->confluence(fromBt(local));
    if (!c) continue;  // legs that do not meet: refused by the scene, kept where it was here
    r.pivot_a = toBt(*c);
    if (r.constraint) r.constraint->setPivotA(r.pivot_a);
  }
}

bool PhysicsWorld::isLine(int handle) const { return m_impl->risers.at(static_cast<size_t>(handle)).line != nullptr; }

LineWork PhysicsWorld::lineWork() const {
  LineWork w;
  for (const Impl::Riser& r : m_impl->risers) {
    if (r.line) w += r.line->work();
  }
  return w;
}

RiserLineState PhysicsWorld::riserLine(int handle) const {
  const Impl::Riser& r = m_impl->risers.at(static_cast<size_t>(handle));
  return r.line ? r.line->lineState() : RiserLineState{};
}

const std::vector<NodeContact>& PhysicsWorld::riserContacts(int handle) const {
  static const std::vector<NodeContact> none;
  const Impl::Riser& r = m_impl->risers.at(static_cast<size_t>(handle));
  return r.line ? r.line->contacts() : none;
}

void PhysicsWorld::addContactShape(int body, std::shared_ptr<const ContactShape> shape, const Vec3& origin_body_m) {
  Impl::Shape s;
  s.shape = std::move(shape);
  s.body = body;
  s.origin = toBt(m_impl->at(body).axes.rotation.conjugate() * origin_body_m);
  m_impl->shapes.push_back(std::move(s));
}

void PhysicsWorld::setAir(double density_kgpm3, const Vec3& wind_mps) {
  m_impl->air.density_kgpm3 = density_kgpm3;
  m_impl->air.wind_mps = wind_mps;
}

void PhysicsWorld::removeRiser(int handle) {
  Impl::Riser& r = m_impl->risers.at(static_cast<size_t>(handle));
  if (!r.active) return;
  r.active = false;
}

bool PhysicsWorld::riserActive(int handle) const {
  return m_impl->risers.at(static_cast<size_t>(handle)).active;
}

void PhysicsWorld::setBreakLoad(int handle, double load_N) {
  m_impl->risers.at(static_cast<size_t>(handle)).break_load_N = load_N;
}

bool PhysicsWorld::riserBroken(int handle) const {
  return m_impl->risers.at(static_cast<size_t>(handle)).broken;
}

void PhysicsWorld::breakOverloaded() {
  for (size_t i = 0; i < m_impl->risers.size(); ++i) {
    Impl::Riser& r = m_impl->risers[i];
    if (!r.active || !(r.break_load_N > 0)) continue;
    const double t = r.tension();
    if (t < r.break_load_N) continue;
    r.step_peak_N = std::max(r.step_peak_N, t);
    removeRiser(static_cast<int>(i));
    r.broken = true;
  }
}

void PhysicsWorld::applyForce(int handle, const Vec3& force_N) {
  m_impl->at(handle).rigid->applyCentralForce(toBt(force_N));
}

void PhysicsWorld::applyTorque(int handle, const Vec3& torque_Nm) {
  m_impl->at(handle).rigid->applyTorque(toBt(torque_Nm));
}

void PhysicsWorld::applyImpulse(int handle, const Vec3& impulse_Ns, const Vec3& r_body) {
  Impl::Body& body = m_impl->at(handle);
  const btVector3 r_world = body.rigid->getWorldTransform().getBasis() * toBt(body.axes.rotation.conjugate() * r_body);
  body.rigid->applyImpulse(toBt(impulse_Ns), r_world);
}

void PhysicsWorld::setBodyState(int handle, const Quat& orientation, const Vec3& velocity_mps, const Vec3& omega_body_radps) {
  Impl::Body& body = m_impl->at(handle);
  btRigidBody& rb = *body.rigid;
  const btTransform t(toBt(orientation * body.axes.rotation), rb.getCenterOfMassPosition());
  rb.setWorldTransform(t);
  rb.setCenterOfMassTransform(t);
  rb.setLinearVelocity(toBt(velocity_mps));
  rb.setAngularVelocity(toBt(orientation * omega_body_radps));
  rb.updateInertiaTensor();
}

// The most substeps one step is split into (a snatch of a stiff riser asks for more).
constexpr int kMaxSubsteps = 64;

void PhysicsWorld::step(double h) {
  for (auto& b : m_impl->bodies) {
    btRigidBody& rb = *b.rigid;
    if (rb.getInvMass() > 0) rb.applyCentralForce(btVector3(0, 0, -m_impl->gravity * b.weight_mass_kg));
  }
  placeConfluences();
  // A step in which a riser snatches is flown in substeps, the forces applied so far held over each
  // (snatch_timing.h).
  double wanted = h;
  for (const auto& r : m_impl->risers) {
    if (!r.active) continue;
    if (r.constraint) wanted = std::min<double>(wanted, r.constraint->stepWanted(h));
    if (r.line) {
      wanted = std::min(wanted, r.line->stepWanted(h, m_impl->lineEnd(r.body_a, r.pivot_a), m_impl->lineEnd(r.body_b, r.pivot_b)));
    }
  }
  const int substeps = wanted < h ? std::min(kMaxSubsteps, static_cast<int>(std::ceil(h / wanted))) : 1;
  for (auto& r : m_impl->risers) r.step_peak_N = 0.0;  // riser() reports at least the last tension
  if (substeps == 1) {
    subStep(h);
    breakOverloaded();
    return;
  }
  std::vector<std::pair<btVector3, btVector3>>& held = m_impl->held_forces;
  held.clear();
  for (const auto& b : m_impl->bodies) held.emplace_back(b.rigid->getTotalForce(), b.rigid->getTotalTorque());
  const double hs = h / substeps;
  for (int i = 0; i < substeps; ++i) {
    if (i > 0) {
      for (size_t b = 0; b < held.size(); ++b) {
        btRigidBody& rb = *m_impl->bodies[b].rigid;
        rb.clearForces();
        rb.applyCentralForce(held[b].first);
        rb.applyTorque(held[b].second);
      }
    }
    subStep(hs);
    for (Impl::Riser& r : m_impl->risers) {
      if (!r.active) continue;
      r.step_peak_N = std::max(r.step_peak_N, r.tension());
    }
    breakOverloaded();
  }
}

void PhysicsWorld::subStep(double h) {
  placeConfluences();
  // Lines first: their end and contact forces join the forces the two-point risers' solve sees.
  m_impl->stepLines(h);
  for (auto& r : m_impl->risers) {
    if (r.active && r.constraint) r.constraint->prepare(h);
  }
  for (auto& r : m_impl->risers) {
    if (r.active && r.constraint) r.constraint->applyForces();
  }
  // Exactly one step of h (engine-notes.md: maxSubSteps 0); forces are cleared afterwards.
  m_impl->world.stepSimulation(h, 0);
}

BodyState PhysicsWorld::body(int handle) const {
  const Impl::Body& body = m_impl->at(handle);
  const btRigidBody& rb = *body.rigid;
  BodyState s;
  s.position_m = fromBt(rb.getCenterOfMassPosition());
  s.orientation = (fromBt(rb.getOrientation()) * body.axes.rotation.conjugate()).normalized();
  s.velocity_mps = fromBt(rb.getLinearVelocity());
  s.omega_world_radps = fromBt(rb.getAngularVelocity());
  s.mass_kg = rb.getInvMass() > 0 ? 1.0 / rb.getInvMass() : 0.0;
  return s;
}

BodyMotion PhysicsWorld::motion(int handle) const {
  const btRigidBody& rb = *m_impl->at(handle).rigid;
  return BodyMotion{fromBt(rb.getCenterOfMassPosition()), fromBt(rb.getLinearVelocity()), fromBt(rb.getAngularVelocity())};
}

RiserState PhysicsWorld::riser(int handle) const {
  const Impl::Riser& r = m_impl->risers.at(static_cast<size_t>(handle));
  RiserState s = r.line ? r.line->state() : r.constraint->state();
  s.step_peak_N = std::max(r.step_peak_N, s.tension_N);
  if (r.bridle) {
    // The legs' shares of a unit pull along the riser's first segment, in body A's principal frame.
    const btRigidBody& a = *m_impl->at(r.body_a).rigid;
    const Vec3 next = r.line ? r.line->firstNode() : s.end_b_m;
    const Vec3 along = next - s.end_a_m;
    s.legs = static_cast<int>(r.bridle->legs().size());
    if (along.norm() > 0) {
      const Vec3 u = fromBt(a.getWorldTransform().getBasis().transpose() * toBt(along.normalized()));
      s.leg_share = r.bridle->legTensions(fromBt(r.pivot_a), u);
    }
  }
  return s;
}

// Each shape where its body is now, with the body's motion (the lines take it as given over the step).
void PhysicsWorld::Impl::placeShapes() {
  placed.clear();
  for (const Shape& s : shapes) {
    const Body& b = at(s.body);
    const btRigidBody& rb = *b.rigid;
    PlacedShape p;
    p.shape = s.shape.get();
    p.body = s.body;
    const btMatrix3x3& basis = rb.getWorldTransform().getBasis();
    p.origin_m = fromBt(rb.getCenterOfMassPosition() + basis * s.origin);
    p.rotation = fromBt(basis) * b.axes.rotation.conjugate().toRotationMatrix();
    p.cg_m = fromBt(rb.getCenterOfMassPosition());
    p.velocity_mps = fromBt(rb.getLinearVelocity());
    p.omega_radps = fromBt(rb.getAngularVelocity());
    p.acceleration_mps2 = fromBt(rb.getTotalForce() * rb.getInvMass());
    p.turning_speed_mps = p.omega_radps.norm() * (p.shape->boundRadius() + (p.cg_m - p.origin_m).norm());
    placed.push_back(p);
  }
}

// Every active line, in handle order: its ends now, its solve, and its forces on the bodies (ends at
// their attach points, twist about the chord, contact reactions where the nodes touch).
void PhysicsWorld::Impl::stepLines(double h) {
  bool any = false;
  for (const Riser& r : risers) any = any || (r.active && r.line);
  if (!any) return;
  placeShapes();
  const Vec3 g(0, 0, -gravity);
  for (Riser& r : risers) {
    if (!r.active || !r.line) continue;
    const LineForces& f = r.line->step(h, lineEnd(r.body_a, r.pivot_a), lineEnd(r.body_b, r.pivot_b), placed, g, air);
    btRigidBody& a = *at(r.body_a).rigid;
    btRigidBody& b = *at(r.body_b).rigid;
    a.applyForce(toBt(f.end_a_N), a.getWorldTransform().getBasis() * r.pivot_a);
    b.applyForce(toBt(f.end_b_N), b.getWorldTransform().getBasis() * r.pivot_b);
    if (f.twist_torque_Nm != 0) {
      a.applyTorque(toBt(f.twist_axis * f.twist_torque_Nm));
      b.applyTorque(toBt(-f.twist_axis * f.twist_torque_Nm));
    }
    for (const LineForces::OnShape& s : f.on_shapes) {
      btRigidBody& body = *at(s.body).rigid;
      body.applyForce(toBt(s.force_N), toBt(s.point_m) - body.getCenterOfMassPosition());
    }
  }
}

int PhysicsWorld::bodyCount() const { return static_cast<int>(m_impl->bodies.size()); }
int PhysicsWorld::riserCount() const { return static_cast<int>(m_impl->risers.size()); }

}  // namespace chutesim
