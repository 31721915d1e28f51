#pragma once
// What a drawn run was and what has happened by a snapshot's time, for the HUD.
#include <string>

namespace chutesim::render {

struct RunLabel {
  std::string strategy;            // e.g. "predictor"
  std::string title;               // e.g. the scene's title (the HUD wraps it on two lines)
  std::string case_text;           // e.g. "12": the campaign case drawn, empty for none
  double release_time_s = -1;      // physical release, -1 if none
  double window_open_time_s = -1;
  double window_close_time_s = -1;
};

}  // namespace chutesim::render
