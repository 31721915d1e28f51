#include "sim/model.h"

namespace chutesim {

Model buildModel(const ScenarioSpec& scene, const CapsuleAero* tables) {
  Model m{scene, tables ? tables->withSpec(scene.vehicle.aero) : CapsuleAero::load(scene.vehicle.aero),
          Atmosphere(scene.atmosphere),
          WindProfile(scene.wind), {}, {}};
  m.derived = deriveQuantities(scene, m.aero);
  const VehicleSpec& v = scene.vehicle;
  m.energy.reference_area_m2 = v.aero.reference_area_m2;
  m.energy.reference_length_m = v.aero.reference_length_m;
  m.energy.cm_alpha_per_rad = m.derived.cm_alpha_per_rad;
  m.energy.cn_beta_per_rad = m.derived.cn_beta_per_rad;
  m.energy.alpha_trim_rad = m.derived.trim_alpha_deg * kDegToRad;
  m.energy.beta_trim_rad = m.derived.trim_beta_deg * kDegToRad;
  m.energy.iyy_kgm2 = v.inertia_kgm2(1, 1);
  m.energy.izz_kgm2 = v.inertia_kgm2(2, 2);
  return m;
}

}  // namespace chutesim
