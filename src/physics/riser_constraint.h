#pragma once
// A tension-only riser as a custom Bullet constraint (engine-notes.md: the form that worked).
// Each step, prepare() solves the backward-Euler tension of the spring-damper along the riser axis,
// including the relative acceleration the forces already applied would give, and the constraint then
// offers Bullet one row whose impulse is pinned to that value through its limits (cfm 0). Slack
// risers offer no row. A release is removeConstraint.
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
// Twist (a second row, angular only): the relative rotation theta of B about the axis is restored by
// k_t = T * twist_arm (multifilar pendulum, T r^2 / L), in the same backward-Euler form:
//   tau = k_t (theta + h dtheta/dt) / (1 + k_t h^2 w_t),  w_t = u.(I_A^-1 + I_B^-1) u
// so a slack riser carries no torque and keeps its twist.
#include <btBulletDynamicsCommon.h>

#include "physics/body_types.h"

namespace chutesim {

class RiserConstraint : public btTypedConstraint {
 public:
  RiserConstraint(btRigidBody& a, const btVector3& pivot_a, btRigidBody& b, const btVector3& pivot_b,
                  const RiserParams& params);
  // The same riser, in the same state, between the copies `a` and `b` of its bodies (a world copy).
  RiserConstraint(const RiserConstraint& other, btRigidBody& a, btRigidBody& b);

  // Computes this step's tension from the bodies' current state and the forces applied so far.
  void prepare(btScalar h);
  // The substep this riser asks for in a step of h (h itself when no snatch is near): reads the
  // bodies' state and the forces applied so far, changes nothing.
  btScalar stepWanted(btScalar h) const;

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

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

  btVector3 m_pivot_a;  // body A principal frame, from its CG
  btVector3 m_pivot_b;
  RiserParams m_params;
  // Geometry of this step, shared by prepare() and getInfo2().
  btVector3 m_axis{0, 0, 1};   // unit vector from A's end to B's end
  btVector3 m_ra{0, 0, 0};     // world lever arms
  btVector3 m_rb{0, 0, 0};
  btScalar m_length = 0;
  btScalar m_tension = 0;
  btScalar m_impulse = 0;
  btScalar m_twist = 0;          // rad, accumulated
  btScalar m_twist_torque = 0;   // N m
  btScalar m_twist_impulse = 0;  // N m s
  btScalar m_snatch_left_s = 0;  // fine steps go on this much longer (s) after a line stretch
  btScalar m_tau_s = 0;          // the axial mode's time constant at the last line stretch
};

}  // namespace chutesim
