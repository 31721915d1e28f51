#pragma once
// Quantities derived from a scene without running it (`chutesim info`): free-flight trim and
// static stability limits from the tables, the hang equilibrium and steady descent under the
// drogues at the window-opening altitude, and the closed-form natural periods of eq. 25-26.
#include "aero/capsule_aero.h"
#include "scene/scenario_spec.h"

namespace chutesim {

struct DerivedQuantities {
  double trim_alpha_deg = 0;            // stable zero of Cm about the CG near heat-shield forward
  double trim_beta_deg = 0;             // stable zero of Cn about the CG
  double cm_alpha_per_rad = 0;          // slope of Cm at trim
  double cn_beta_per_rad = 0;           // slope of Cn at trim
  double stability_limit_low_deg = 0;   // unstable zeros of Cm bracketing the trim
  double stability_limit_high_deg = 0;
  double apex_trim_alpha_deg = 0;       // the stable apex-forward trim
  int drogues = 0;                      // drogues that deploy (failures removed)
  double drogue_drag_area_m2 = 0;       // their full-open CdS, summed
  double attach_radius_m = 0;           // |R| of eq. 11, over the deployed drogues weighted by drag area
  Vec3 attach_arm_m = Vec3::Zero();     // R (CG to attach point) of the deployed drogues weighted by their
                                        // drag areas (their resultant's lever arm), body axes
  double attach_alpha_deg = 0;          // geometric angle of R (eq. 11-12): zero riser moment here
  double hang_alpha_deg = 0;            // equilibrium of riser and static aero moments (eq. 7, 18)
  double window_altitude_m = 0;
  double descent_speed_mps = 0;         // mg = q (CdS_drogues + CdS_capsule)
  double mach = 0;
  double qbar_Pa = 0;
  double period_alpha_s = 0;            // eq. 25-26 under the drogues
  double period_beta_s = 0;
  double period_free_alpha_s = 0;       // eq. 25-26 with (CdS)_chute = 0
  double period_free_beta_s = 0;
};

DerivedQuantities deriveQuantities(const ScenarioSpec& scene, const CapsuleAero& aero);

}  // namespace chutesim
