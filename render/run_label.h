#pragma once
// What a drawn run was and what has happened by a snapshot's time, for the HUD.
#include <limits>
#include <string>

namespace chutesim::render {

struct RunLabel {
  std::string strategy;            // e.g. "predictor"
  std::string title;               // e.g. the scene's title (the HUD wraps it on two lines)
  std::string case_text;           // e.g. "12": the campaign case drawn, empty for none
  double release_time_s = -1;      // physical release, -1 if none
  double window_open_time_s = -1;
  double window_close_time_s = -1;
  // Of the vehicle and the run (issue 18: the HUD follows the vehicle, not one capsule):
  double trim_band_low_deg = std::numeric_limits<double>::quiet_NaN();   // the dial's green band, total
  double trim_band_high_deg = std::numeric_limits<double>::quiet_NaN();  // AoA (deg); none when NaN
  double tension_full_scale_N = std::numeric_limits<double>::quiet_NaN(); // red at and above; required
};

// The full-scale tension of the riser colours for a run whose largest riser tension is `peak_N`: the
// next 1, 2 or 5 times a power of ten kN at or above it (a 161 kN peak: 200 kN), 1 kN at least.
double tensionFullScale(double peak_N);

}  // namespace chutesim::render
