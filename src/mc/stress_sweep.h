#pragma once
// A riser-contact stress sweep (issue 7): the capsule's air angles and body rates imposed at a
// chosen event on every point of a grid, each point flown for a number of Monte Carlo cases
// (dispersed as in a campaign, case c the same draw at every point: paired), with riser lines
// touching the capsule. Results are appended as each run finishes and a resume recomputes nothing
// finished. The folder:
//   stress.json   the sweep (scene, event, grid, cases, seed) and the unwrapped capsule surface
//   runs.csv      one row per (point, case): outcome, min total AoA, contact, peak force, damage
//   contacts.csv  one row per contact interval: point, case, riser, node, zone, times, place, loads
//   grid.csv      one row per grid point (written at the end, from runs.csv)
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/scenario_spec.h"

namespace chutesim::mc {

// One axis of the grid: a parameter imposed at the event and its values.
struct GridAxis {
  std::string name;  // alpha_deg, beta_deg, p_dps, q_dps, r_dps
  std::vector<double> values;
};
// The parameters a grid may sweep.
const std::vector<std::string>& gridParameters();
// "NAME=lo:hi:step" (inclusive of hi when a whole number of steps reaches it) or "NAME=v1,v2,...";
// throws std::invalid_argument naming what is wrong.
GridAxis parseGridAxis(const std::string& text);

struct StressOptions {
  std::vector<GridAxis> grid;
  std::string event = "release";
  long cases_per_point = 1;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string out_dir = "out/stress";
  bool resume = false;
};

struct StressReport {
  long points = 0;
  long runs = 0;            // points x cases
  long runs_written = 0;    // this invocation
  long runs_resumed = 0;
  long failures = 0;
  long long steps = 0;      // physics steps of this invocation
};

long gridPointCount(const std::vector<GridAxis>& grid);  // saturates above the limit of 100,000 runs
// The parameter values of grid point `point` (the first axis varies fastest).
std::vector<double> gridPoint(const std::vector<GridAxis>& grid, long point);

StressReport runStress(const ScenarioSpec& nominal, const StressOptions& options,
                       const std::function<void(long, long)>& progress = {});

}  // namespace chutesim::mc
