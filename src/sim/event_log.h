#pragma once
// Discrete events of a run (mortar fire, line stretch, disreef, window, release, ...).
#include <string>
#include <vector>

namespace chutesim {

struct Event {
  double t_s = 0;
  std::string name;     // e.g. "line_stretch"
  std::string subject;  // e.g. "drogue_1", or empty for whole-vehicle events
  double altitude_m = 0;
  std::string detail;   // free text, e.g. "stage 2 of 3"
};

using EventLog = std::vector<Event>;

}  // namespace chutesim
