#pragma once
// The Bullet multibody world: rigid bodies joined by tension-only risers, stepped at a fixed step by
// the executive. Forces are applied at the top of every step and are cleared by the step.
#include <memory>
#include <vector>

#include "physics/body_types.h"
#include "physics/contact_shape.h"

namespace chutesim {

class PhysicsWorld {
 public:
  explicit PhysicsWorld(double gravity_mps2);
  ~PhysicsWorld();
  // A copy in the same state, body for body and riser for riser under the same handles, that steps
  // on bit-identically to the original (the shared ride of a campaign branches a case this way).
  PhysicsWorld(const PhysicsWorld& other);
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Adds a body; returns its handle (creation order fixes simulation order: determinism contract).
  int addBody(const BodyDesc& desc);
  // Changes mass and inertia, keeping velocity: with the apparent-mass force of the caller this is
  // m dv/dt = F - dm/dt v_rel (sim/air_loads.cpp, applyCanopyAero). Gravity acts on weight_mass_kg
  // only: a canopy's apparent mass is inertia, never weight.
  void setMass(int body, double mass_kg, const Mat3& inertia_kgm2, double weight_mass_kg);

  // Adds a riser between body-fixed points (body axes, from each CG); returns its handle.
  int addRiser(int body_a, const Vec3& r_a_body, int body_b, const Vec3& r_b_body, const RiserParams& p);
  // Adds a riser as a line of segments that touches the contact shapes (physics/riser_line.h), in
  // the same handle space as addRiser: riser(), removeRiser() and riserActive() take either.
  int addRiserLine(int body_a, const Vec3& r_a_body, int body_b, const Vec3& r_b_body, const RiserLineParams& p);
  // Hangs end A of a riser on a bridle (core/bridle.h): legs from anchors on body A (body axes,
  // from its CG) to a confluence, which each substep places where the riser pulls it; the riser
  // runs from there. The legs must meet (the scene checks it).
  void setBridle(int riser, const std::vector<BridleLeg>& legs_body);
  bool isLine(int riser) const;
  RiserLineState riserLine(int riser) const;  // empty for a two-point riser
  // What every riser line stepped so far has cost, removed ones included (the benchmark's figures).
  LineWork lineWork() const;
  // Its touching nodes after the last step, without copying the line (empty for a two-point riser).
  const std::vector<NodeContact>& riserContacts(int riser) const;
  // Gives a body a solid that riser lines collide with; `origin_body_m` is the shape frame's origin
  // in body axes (from the CG), the shape's axes being the body's.
  void addContactShape(int body, std::shared_ptr<const ContactShape> shape, const Vec3& origin_body_m);
  // The air the lines' nodes move through for the coming steps (their cross-flow drag).
  void setAir(double density_kgpm3, const Vec3& wind_mps);
  // Removes a riser: it pulls no more (a drogue release, or a re-rigging).
  void removeRiser(int riser);
  bool riserActive(int riser) const;
  // A riser that breaks (failure riser_break): from the first substep whose tension reaches
  // `load_N` it pulls no more, removed as removeRiser does; riserBroken() then says so.
  void setBreakLoad(int riser, double load_N);
  bool riserBroken(int riser) const;

  // Force through the CG and torque, world axes, for the coming step only. Gravity is added by step().
  void applyForce(int body, const Vec3& force_N);
  void applyTorque(int body, const Vec3& torque_Nm);
  // An instantaneous impulse at a body-fixed point (body axes), e.g. a mortar's reaction.
  void applyImpulse(int body, const Vec3& impulse_Ns_world, const Vec3& r_body);

  // Sets a body's attitude (body -> world), velocity (world) and body rates at once, its position
  // kept: an analysis imposing a state at an event (stress sweeps).
  void setBodyState(int body, const Quat& orientation, const Vec3& velocity_mps, const Vec3& omega_body_radps);
  // One step of h seconds: gravity, risers (implicit tension), then Bullet's integrator.
  void step(double h_s);

  BodyState body(int handle) const;
  BodyMotion motion(int handle) const;
  RiserState riser(int handle) const;
  int bodyCount() const;
  int riserCount() const;

 private:
  void subStep(double h_s);
  void placeConfluences();  // each bridled riser's end A where its riser now pulls it
  void breakOverloaded();  // after each substep: the risers whose tension reached their break load go
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace chutesim
