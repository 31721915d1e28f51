#pragma once
// What a force at a point fixed in a Bullet body does to that point over a step (world axes; r is
// the point's lever arm from the CG): the risers' implicit solves need both.
#include <btBulletDynamicsCommon.h>

namespace chutesim {

// Acceleration of a body-fixed point from the forces accumulated on the body for this step:
// a = F/m + alpha x r + w x (w x r), alpha = I^-1 tau (gyroscopic torque neglected over one step).
inline btVector3 pointAcceleration(const btRigidBody& body, const btVector3& r) {
  const btVector3 w = body.getAngularVelocity();
  const btVector3 alpha = body.getInvInertiaTensorWorld() * body.getTotalTorque();
  return body.getTotalForce() * body.getInvMass() + alpha.cross(r) + w.cross(w.cross(r));
}

// The point's inverse mass along unit n: dv.n = w (F.n) for a force F along n at the point.
inline btScalar inverseMassAlong(const btRigidBody& body, const btVector3& r, const btVector3& n) {
  const btVector3 rn = r.cross(n);
  return body.getInvMass() + rn.dot(body.getInvInertiaTensorWorld() * rn);
}

// The point's inverse mass matrix W: dv = W F = F/m - r x (I^-1 (r x F)) for a force F at the point.
inline btMatrix3x3 pointInverseMass(const btRigidBody& body, const btVector3& r) {
  const btMatrix3x3 rx(0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0);
  const btScalar m = body.getInvMass();
  const btMatrix3x3 diag(m, 0, 0, 0, m, 0, 0, 0, m);
  return diag - rx * body.getInvInertiaTensorWorld() * rx;
}

}  // namespace chutesim
