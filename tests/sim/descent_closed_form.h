#pragma once
// What the closed-form descent tests share (terminal_velocity_test.cpp, opening_loads_test.cpp,
// descent_in_gusts_test.cpp): the capsule's own drag area at its attitude, and the cluster on its
// mains, m g = q sum(CdS).
#include "core/air_angles.h"
#include "scene/scenario_spec.h"
#include "sim/capsule_sample.h"
#include "sim/model.h"

namespace chutesim::test {

// The capsule's drag area along its air-relative velocity, from its tables at the sample's attitude
// and Mach (m^2).
inline double capsuleDragArea_m2(const Model& model, const CapsuleSample& c) {
  const AeroCoefficients k = model.aero.coefficients(c.alpha_rad, c.beta_rad, c.mach);
  const Vec3 u = freestreamDirection(c.alpha_rad, c.beta_rad);
  return model.scene.vehicle.aero.reference_area_m2 * -(Vec3(-k.CA, k.CY, -k.CN).dot(u));
}

// The cluster once the drogues are released: the capsule and each main's canopy weigh (the
// apparent mass is inertia only, docs/model.md), and each main pulls with its last stage's CdS.
struct MainsCluster {
  double weight_mass_kg = 0;
  double drag_area_m2 = 0;
};
inline MainsCluster mainsCluster(const ScenarioSpec& s) {
  MainsCluster m{s.vehicle.mass_kg, 0.0};
  for (const ParachuteSpec& p : s.parachutes) {
    if (p.kind == ParachuteKind::kDrogue) continue;  // released
    const double count = static_cast<double>(p.attach_m.size());
    m.weight_mass_kg += p.canopy_mass_kg * count;
    m.drag_area_m2 += p.stages.back().drag_area_m2 * count;
  }
  return m;
}

}  // namespace chutesim::test
