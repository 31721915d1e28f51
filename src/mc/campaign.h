#pragma once
// A Monte Carlo campaign: every case of a shard, dispersed from the scene by (seed, case index),
// flown by every strategy on the same dispersed case (paired), with results appended as they finish
// so that nothing finished is lost, and a resume that recomputes nothing finished.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/scenario_spec.h"

namespace chutesim::mc {

struct CampaignOptions {
  std::uint64_t seed = 1;
  long cases = 100;
  std::vector<std::string> strategies = {"time", "baseline", "modified", "predictor"};
  int threads = 1;
  std::string out_dir = "out/mc";
  int shard_index = 0;   // K of --shard K/N, 0-based
  int shard_count = 1;   // N
  bool resume = false;
  double oracle_grid_s = 0.1;  // the oracle's grid in a campaign (coarser than a single run's)
};

struct CampaignReport {
  long cases_in_shard = 0;
  long rows_written = 0;     // this invocation
  long rows_resumed = 0;     // found finished in cases.csv
  long failures = 0;
  // Physics steps of this invocation: flown (each ride once, then each branch from its branch point)
  // and what straight runs of every row would have flown; the ratio is the shared ride's saving.
  // The oracle's trials are not counted.
  long long steps_flown = 0;
  long long steps_straight = 0;
};

// Runs the campaign; `progress(done, total)` is called as rows finish (from worker threads, serialised).
CampaignReport runCampaign(const ScenarioSpec& nominal, const CampaignOptions& options,
                           const std::function<void(long, long)>& progress = {});

// The seed of one case's random streams (turbulence), derived from the campaign seed and the case.
std::uint64_t caseSeed(std::uint64_t seed, std::uint64_t case_index);

}  // namespace chutesim::mc
