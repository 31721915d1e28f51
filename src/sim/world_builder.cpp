#include "sim/world_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/air_angles.h"
#include "physics/physics_world.h"

namespace chutesim {
namespace {

Mat3 canopyInertia(const ParachuteSpec& spec, double mass) {
  const double r = std::max(0.5 * spec.nominal_diameter_m * spec.inflated_diameter_ratio, 0.2);
  return Mat3::Identity() * (0.4 * mass * r * r);
}

// The engine's view of the scene's riser: the same fields under the same names (physics may not
// see the scene, DESIGN.md), set by name so that no reorder can swap two of them.
RiserParams riserParams(const RiserSpec& r) {
  return RiserParams{.length_m = r.length_m, .stiffness_Npm = r.stiffness_Npm, .damping_Nspm = r.damping_Nspm,
                     .twist_arm_m = r.twist_arm_m};
}

}  // namespace

Quat attitudeFromAirAngles(const Vec3& v_air_world, double alpha, double beta, double phi) {
  const Vec3 x = v_air_world.normalized();
  Vec3 down = Vec3(0, 0, -1) - x * x.dot(Vec3(0, 0, -1));
  if (down.norm() < 1e-6) down = Vec3(0, 1, 0) - x * x.dot(Vec3(0, 1, 0));  // vertical flight
  const Vec3 z = down.normalized();
  Mat3 world_from_fs;
  world_from_fs.col(0) = x;
  world_from_fs.col(1) = z.cross(x);
  world_from_fs.col(2) = z;
  const Mat3 world_from_body = world_from_fs * freestreamToBody(phi, alpha, beta).transpose();
  return Quat(world_from_body).normalized();
}

int addCapsule(PhysicsWorld& world, const Model& model) {
  const ScenarioSpec& scene = model.scene;
  const InitialStateSpec& init = scene.initial;
  const Vec3 dir(std::cos(init.flight_path_rad) * std::sin(init.heading_rad),
                 std::cos(init.flight_path_rad) * std::cos(init.heading_rad), std::sin(init.flight_path_rad));
  const Vec3 wind = model.wind.at(init.altitude_m);
  const Vec3 v_air = init.speed_mps * dir;
  BodyDesc capsule;
  capsule.mass_kg = scene.vehicle.mass_kg;
  capsule.inertia_kgm2 = scene.vehicle.inertia_kgm2;
  capsule.position_m = Vec3(0, 0, init.altitude_m);
  capsule.orientation = attitudeFromAirAngles(v_air, init.alpha_rad, init.beta_rad, init.bank_rad);
  capsule.velocity_mps = v_air + wind;
  capsule.omega_body_radps = init.rates_radps;
  const int body = world.addBody(capsule);
  // The surface is in the structural frame; the body's origin is the CG, its axes the same.
  if (model.capsule_contact) world.addContactShape(body, model.capsule_contact, -scene.vehicle.cg());
  return body;
}

namespace {
constexpr double kNever_s = std::numeric_limits<double>::infinity();  // a timer that never elapses
}  // namespace

std::vector<Canopy> stowedCanopies(const ScenarioSpec& scene) {
  std::vector<Canopy> canopies;
  for (const ParachuteSpec& spec : scene.parachutes) {
    for (size_t i = 0; i < spec.attach_m.size(); ++i) {
      Canopy c;
      c.spec = &spec;
      c.index = static_cast<int>(i);
      c.label = spec.name + "_" + std::to_string(i + 1);
      c.attach_body = spec.attach_m[i] - scene.vehicle.cg();
      c.legs_body = spec.bridle(i, scene.vehicle.cg());
      c.leg_peak_N.assign(c.legs_body.size(), 0.0);
      std::vector<StageSpec> stages = spec.stages;
      for (const FailureSpec& f : scene.failures) {
        if (f.parachute != spec.name || f.index != c.index) continue;
        if (f.mode == "no_deploy") c.phase = CanopyPhase::kFailed;
        if (f.mode == "riser_break") c.break_load_N = f.load_N;
        // The stage's cutter never fires: its timer never elapses, the canopy stays at the stage before.
        if (f.mode == "reefing_cut_fails") stages[static_cast<size_t>(f.stage - 1)].delay_s = kNever_s;
        if (f.mode == "late_disreef") stages[static_cast<size_t>(f.stage - 1)].delay_s += f.delay_s;
      }
      c.inflation = CanopyInflation(std::move(stages), spec.nominal_diameter_m, spec.packed_drag_area_m2);
      c.drag_area_m2 = spec.packed_drag_area_m2;
      c.stage_loads.resize(spec.stages.size());
      for (size_t k = 0; k < spec.stages.size(); ++k) c.stage_loads[k].drag_area_m2 = spec.stages[k].drag_area_m2;
      canopies.push_back(std::move(c));
    }
  }
  // Each main knows its pilot: the pilot of the same index among the parachute it names.
  for (Canopy& main : canopies) {
    if (main.spec->kind != ParachuteKind::kMain) continue;
    for (size_t j = 0; j < canopies.size(); ++j) {
      if (canopies[j].spec->name == main.spec->extracted_by && canopies[j].index == main.index) {
        main.pilot = static_cast<int>(j);
      }
    }
  }
  return canopies;
}

int addCanopyBody(PhysicsWorld& world, const ParachuteSpec& spec, const Vec3& position_m, const Vec3& velocity_mps) {
  BodyDesc pack;
  pack.mass_kg = spec.canopy_mass_kg;
  pack.inertia_kgm2 = canopyInertia(spec, pack.mass_kg);
  pack.position_m = position_m;
  pack.velocity_mps = velocity_mps;
  return world.addBody(pack);
}

void setCanopyMass(PhysicsWorld& world, int body, const ParachuteSpec& spec, double apparent_mass_kg) {
  const double mass = spec.canopy_mass_kg + apparent_mass_kg;
  world.setMass(body, mass, canopyInertia(spec, mass), spec.canopy_mass_kg);
}

int addParachuteRiser(PhysicsWorld& world, int a, const Vec3& r_a, int b, const ParachuteSpec& spec) {
  if (!spec.riser.line) return world.addRiser(a, r_a, b, Vec3::Zero(), riserParams(spec.riser));
  const RiserSpec::Line& l = *spec.riser.line;
  const RiserLineParams p{.riser = riserParams(spec.riser),
                          .segments = l.segments,
                          .mass_per_length_kgpm = l.mass_per_length_kgpm,
                          .thickness_m = l.thickness_m,
                          .friction = l.friction,
                          .drag_width_m = l.drag_width_m,
                          .drag_coefficient = l.drag_coefficient,
                          .stowed = true};
  return world.addRiserLine(a, r_a, b, Vec3::Zero(), p);
}

}  // namespace chutesim
