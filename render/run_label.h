#pragma once
// What a drawn run was and what has happened by a snapshot's time, for the HUD.
#include <string>

namespace chutesim::render {

struct RunLabel {
  std::string strategy;            // e.g. "predictor"
  std::string title;               // e.g. the scene's title and case
  double release_time_s = -1;      // physical release, -1 if none
  double window_open_time_s = -1;
  double window_close_time_s = -1;
};

}  // namespace chutesim::render
