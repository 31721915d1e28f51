#include "sim/oracle.h"

#include <cmath>

#include "sim/simulation.h"

namespace chutesim {

OracleResult runOracle(const Model& model, std::uint64_t seed, double grid_s,
                       const std::function<void(int, int)>& progress) {
  RunOptions options;
  options.seed = seed;
  options.ride = true;
  Simulation ride(model, options);
  ride.runToBranch();
  return runOracle(ride, model.scene.sequence.window.length_s, grid_s, progress);
}

OracleResult runOracle(const Simulation& ride, double length, double grid_s,
                       const std::function<void(int, int)>& progress) {
  OracleResult out;
  // Offsets strictly inside the window: at the close itself the release is forced anyway.
  const int n = static_cast<int>(std::floor(length / grid_s - 1e-9)) + 1;
  out.trials.reserve(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    // Whole nanoseconds, so that 0.6 s prints as 0.6 (the tick arithmetic rounds it anyway).
    const double offset = std::round(k * grid_s * 1e9) / 1e9;
    const CaseResult r = ride.branchScheduled(offset, /*end_at_main_inflation=*/true).run();
    OracleTrial t;
    t.offset_s = offset;
    t.release_command_time_s = r.release_command_time_s;
    t.min_alpha_total_deg = r.min_alpha_total_deg;
    t.apex_forward = r.apex_forward;
    t.outcome = r.outcome;
    out.trials.push_back(t);
    if (r.outcome == Outcome::kCompleted && (out.best < 0 || t.min_alpha_total_deg > out.best_min_alpha_total_deg)) {
      out.best = k;
      out.best_offset_s = t.offset_s;
      out.best_min_alpha_total_deg = t.min_alpha_total_deg;
    }
    if (progress) progress(k + 1, n);
  }
  return out;
}

}  // namespace chutesim
