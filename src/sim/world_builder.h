#pragma once
// The world of one case, built (sim/world_builder.cpp): the capsule at the scene's initial state,
// the canopies stowed in it, and the bodies and risers that the deployment sequence adds as packs
// and bags leave the capsule.
#include <vector>

#include "core/vec.h"
#include "sim/canopy.h"
#include "sim/model.h"

namespace chutesim {

class PhysicsWorld;

// Body-to-world attitude that puts the air-relative velocity at (alpha, beta) with bank phi about
// it (eq. 2). The freestream frame has x along the velocity and z toward the local down, as far as
// the velocity allows.
Quat attitudeFromAirAngles(const Vec3& v_air_world, double alpha_rad, double beta_rad, double phi_rad);

// The capsule at the scene's initial state: inertial velocity from flight-path angle, heading and
// the wind at its altitude, attitude from the air angles; with the model's contact surface (riser
// lines) when it has one. Returns its body handle.
int addCapsule(PhysicsWorld& world, const Model& model);

// Every canopy of the scene in its pack, in scene order (kinds, then attach points), labelled
// "<name>_<k>"; the ones a <failure> names never deploy; each main knows its pilot.
std::vector<Canopy> stowedCanopies(const ScenarioSpec& scene);

// A pack or bag of `spec` leaving the capsule at `position_m` with `velocity_mps`. Its inertia is
// a solid sphere of the inflated radius: risers attach at the centre of mass, so the canopy's
// attitude does not feed back on the capsule; the inertia only keeps Bullet well posed.
int addCanopyBody(PhysicsWorld& world, const ParachuteSpec& spec, const Vec3& position_m, const Vec3& velocity_mps);

// The canopy's mass and inertia when it carries `apparent_mass_kg` of air.
void setCanopyMass(PhysicsWorld& world, int body, const ParachuteSpec& spec, double apparent_mass_kg);

// A riser of the parachute between body-fixed points, as a line when the scene says so. A line
// starts in the bag at end B (the canopy's pack, or the main's bag) and pays out as it leaves.
int addParachuteRiser(PhysicsWorld& world, int body_a, const Vec3& r_a_body, int body_b, const ParachuteSpec& spec);

}  // namespace chutesim
