#pragma once
// A tension-only riser between two Bullet bodies. Each step, prepare() solves the backward-Euler
// tension of the spring-damper along the riser axis, including the relative acceleration the forces
// already applied would give; applyForces() then applies it to both ends as forces for the step
// (and the twist torque about the axis). Until issue 19 the tension went to Bullet as a constraint
// row whose impulse was pinned to it by its limits (cfm 0, engine-notes.md's measured form): the
// solver only applied that impulse, to both bodies, the same as the force applied over the step,
// at the cost of its row setup, iterations and write-back (13 % of a campaign's step). Applied as
// forces, the results differ by round-off only (1e-9 relative). A release removes the riser.
//
// Backward Euler on the stretch e = |pB - pA| - L0, with w the inverse effective mass along the axis:
//   de'/dt = de/dt + h (a_ext - w T),  e' = e + h de'/dt,  T = k e' + c de'/dt
//   =>  T = [k e + (k h + c)(de/dt + h a_ext)] / (1 + (k h + c) h w)
// which stays stable for any k at any step (the explicit spring chatters at high stiffness).
// Tension only, spring and damper together: the riser pulls only if its end-of-step length exceeds
// its rest length. With e'_free = e + h (de/dt + h a_ext) the end-of-step stretch without tension,
//   e'_free <= 0          slack, T = 0 (the damper must not pull a riser that stays slack);
//   T <= 0                slack (the riser is stretched but opening faster than the spring pulls);
//   e'(T) = e'_free - h^2 w T < 0   the damper would pull the ends past the rest length: T is cut
//                         to e'_free / (h^2 w), so that the riser ends the step exactly at its length.
//
// Line stretch (a snatch) is resolved on finer steps (snatch_timing.h), so the snatch peak c v
// (massless riser, eq. of a two-body spring-damper) is resolved to about 1 %.
//
// Twist (angular only): the relative rotation theta of B about the axis is restored by
// k_t = T * twist_arm (multifilar pendulum, T r^2 / L), in the same backward-Euler form:
//   tau = k_t (theta + h dtheta/dt) / (1 + k_t h^2 w_t),  w_t = u.(I_A^-1 + I_B^-1) u
// so a slack riser carries no torque and keeps its twist.
#include <btBulletDynamicsCommon.h>

#include "physics/body_types.h"

namespace chutesim {

class RiserConstraint {
 public:
  RiserConstraint(btRigidBody& a, const btVector3& pivot_a, btRigidBody& b, const btVector3& pivot_b,
                  const RiserParams& params);
  // The same riser, in the same state, between the copies `a` and `b` of its bodies (a world copy).
  RiserConstraint(const RiserConstraint& other, btRigidBody& a, btRigidBody& b);

  // Computes this step's tension from the bodies' current state and the forces applied so far.
  void prepare(btScalar h);
  // Applies the tension prepare() found, and the twist torque, to both bodies for this step. Every
  // riser is prepared before any applies (each sees only the other forces, as a solver row would).
  void applyForces();
  // The substep this riser asks for in a step of h (h itself when no snatch is near): reads the
  // bodies' state and the forces applied so far, changes nothing.
  btScalar stepWanted(btScalar h) const;

  const btRigidBody& bodyA() const { return *m_a; }
  const btRigidBody& bodyB() const { return *m_b; }

  RiserState state() const;
  // End A's point (body A principal frame, from its CG): a bridle's confluence moves it.
  void setPivotA(const btVector3& pivot_a) { m_pivot_a = pivot_a; }
  // End B's world position.
  btVector3 endB() const;
  btScalar tension() const { return m_tension; }  // N, over the last (sub)step

 private:
  // The axial state of the riser this step: stretch e, its rate, the relative acceleration along the
  // axis from the forces applied so far (a_ext) and the inverse effective mass along it (w).
  struct Axial {
    bool valid = false;  // false: coincident ends, no axis
    btVector3 axis{0, 0, 1}, ra{0, 0, 0}, rb{0, 0, 0}, dv{0, 0, 0};
    btScalar length = 0, stretch = 0, stretch_rate = 0, a_ext = 0, w = 0;
  };
  Axial axial() const;
  btVector3 separation(btVector3& ra, btVector3& rb) const;
  // tau = min(1/(c w), 1/sqrt(k w)) of the axial mode, s.

  btRigidBody* m_a;
  btRigidBody* m_b;
  btVector3 m_pivot_a;  // body A principal frame, from its CG
  btVector3 m_pivot_b;
  RiserParams m_params;
  // Geometry of this step, shared by prepare() and applyForces().
  btVector3 m_axis{0, 0, 1};   // unit vector from A's end to B's end
  btVector3 m_ra{0, 0, 0};     // world lever arms
  btVector3 m_rb{0, 0, 0};
  btScalar m_length = 0;
  btScalar m_tension = 0;
  btScalar m_twist = 0;          // rad, accumulated
  btScalar m_twist_torque = 0;   // N m
  btScalar m_snatch_left_s = 0;  // fine steps go on this much longer (s) after a line stretch
  btScalar m_tau_s = 0;          // the axial mode's time constant at the last line stretch
};

}  // namespace chutesim
