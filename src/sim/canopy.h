#pragma once
// One parachute of a kind at run time: its phase, its body and riser in the physics world, its
// inflation and its apparent mass (the air's forces on it: aero/canopy_aero.h).
#include <string>
#include <vector>

#include "aero/canopy_inflation.h"
#include "core/bridle.h"
#include "core/vec.h"
#include "scene/scenario_spec.h"
#include "sim/case_result.h"

namespace chutesim {

enum class CanopyPhase {
  kStowed,    // in the capsule
  kFailed,    // never leaves the capsule (failure mode no_deploy)
  kDeploying, // mortar fired or bag extracted; lines paying out, packed drag only
  kInflating, // line stretch passed: drag area follows the stages
  kReleased,  // riser cut (drogue release)
};

struct Canopy {
  const ParachuteSpec* spec = nullptr;
  int index = 0;            // which one of its kind
  std::string label;        // e.g. "drogue_1" (1-based in names, as analysts count)
  CanopyPhase phase = CanopyPhase::kStowed;
  Vec3 attach_body = Vec3::Zero();  // capsule body axes, from the CG
  std::vector<BridleLeg> legs_body; // its bridle's legs, anchors in capsule body axes from the CG (none: no bridle)
  std::vector<double> leg_peak_N;   // each leg's peak tension over the run
  int body = -1;            // physics handle, -1 until it exists
  int riser = -1;           // riser to the capsule (for a pilot: to the capsule, then to its bag)
  CanopyInflation inflation;
  double drag_area_m2 = 0;
  double apparent_mass_kg = 0;
  double peak_tension_N = 0;
  double break_load_N = 0;  // > 0: the riser breaks the first time its tension reaches this (failure riser_break)
  double peak_tension_time_s = 0;
  int loads_stage = -1;        // the stage whose q was last taken for its opening load
  bool pulled = false;         // its riser has pulled once
  bool snatching = false;      // in the snatch (case_result.h, RiserPeak)
  double snatch_last_N = 0;    // the riser's tension at the last step of the snatch
  LoadPeak snatch;
  std::vector<LoadPeak> stage_loads;  // one per stage
  int pilot = -1;           // main: index of its pilot among the canopies
};

}  // namespace chutesim
