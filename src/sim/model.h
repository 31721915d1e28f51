#pragma once
// The read-only model of a scene (DESIGN.md convention 4): the spec plus everything loaded or
// derived from it. Built once, shared by every case and strategy that flies it; never changes while
// a case runs.
#include <memory>

#include "aero/atmosphere.h"
#include "aero/capsule_aero.h"
#include "aero/wind_profile.h"
#include "scene/scenario_spec.h"
#include "chutesim/sdr/energy_metric.h"
#include "sim/derived_quantities.h"

namespace chutesim {

class ContactShape;

struct Model {
  ScenarioSpec scene;
  CapsuleAero aero;
  Atmosphere atmosphere;
  WindProfile wind;
  DerivedQuantities derived;
  sdr::EnergyParams energy;  // eq. 31 parameters from the same tables the truth model flies
  // The capsule's contact surface from the vehicle's <mesh> (structural frame), when a riser is a
  // <line> (riser contact, issue 7); null otherwise.
  std::shared_ptr<const ContactShape> capsule_contact;
  bool hasRiserLines() const;
};

// Loads the aero tables and derives the rest; throws InputError for bad tables. With `tables`, the
// capsule tables already loaded for another case are reused (a campaign reads its CSV files once).
// Likewise `contact`, the capsule's contact surface already built from the same mesh.
Model buildModel(const ScenarioSpec& scene, const CapsuleAero* tables = nullptr,
                 std::shared_ptr<const ContactShape> contact = nullptr);

}  // namespace chutesim
