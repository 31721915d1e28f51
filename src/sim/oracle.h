#pragma once
// The hindsight-optimal bound (analysis, not flight software): fly one case with release commands
// tried across the whole window on a grid, and report the best minimum total angle of attack any
// release time could have reached. It shows how far each strategy is from the best possible.
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/case_result.h"
#include "sim/model.h"

namespace chutesim {

class Simulation;

struct OracleTrial {
  double offset_s = 0;            // release command after window open
  double release_command_time_s = 0;
  double min_alpha_total_deg = 0;
  bool apex_forward = false;
  Outcome outcome = Outcome::kCompleted;
};

struct OracleResult {
  std::vector<OracleTrial> trials;  // in offset order
  int best = -1;                    // index of the highest min total AoA (earliest on ties)
  double best_offset_s = -1;
  double best_min_alpha_total_deg = 0;
};

// Tries offsets 0, grid, 2 grid, ... up to the window length, each a branch of one shared ride
// flown to main first-stage inflation, where its minimum total AoA is final. A trial's outcome is
// therefore that of the flight to main inflation. `progress` (optional) is told the number of trials
// done and the total.
OracleResult runOracle(const Model& model, std::uint64_t seed, double grid_s,
                       const std::function<void(int, int)>& progress = {});
// The same from a ride already at its branch point (a campaign's, shared with the strategies).
OracleResult runOracle(const Simulation& ride, double window_length_s, double grid_s,
                       const std::function<void(int, int)>& progress = {});

}  // namespace chutesim
