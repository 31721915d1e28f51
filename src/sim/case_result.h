#pragma once
// What one run produces: the per-case metrics of the truth-model issue and the outcome.
#include <string>
#include <vector>

#include "sim/event_log.h"

namespace chutesim {

enum class Outcome { kCompleted, kNumericFault, kTimedOut };

struct RiserPeak {
  std::string name;      // e.g. "drogue_1"
  double tension_N = 0;  // peak over the run
  double time_s = 0;     // when it occurred
};

struct CaseResult {
  Outcome outcome = Outcome::kCompleted;
  std::string diagnostic;              // why a run failed: what, when, which body
  std::string strategy;
  unsigned long long seed = 0;
  long long steps = 0;
  double end_time_s = 0;

  double window_open_time_s = -1;      // -1: never opened
  double window_open_altitude_m = 0;
  double release_command_time_s = -1;
  std::string release_reason;          // why the flight software commanded it (sdr::reasonName)
  long long sdr_frames = 0;            // flight-software frames run
  long long sdr_invalid_frames = 0;    // frames with an invalid navigated state (ignored)
  double release_time_s = -1;          // physical release (command + latency)
  double release_altitude_m = 0;
  double release_alpha_deg = 0, release_beta_deg = 0, release_alpha_total_deg = 0;
  double release_p_dps = 0, release_q_dps = 0, release_r_dps = 0;
  double release_qbar_Pa = 0, release_speed_mps = 0;
  double energy_at_release_J = 0;      // eq. 31 with the sign of eq. 30

  double bag_extraction_time_s = -1;   // first main bag extraction
  double alpha_at_bag_extraction_deg = 0, beta_at_bag_extraction_deg = 0;
  double main_inflation_start_s = -1;  // first main line stretch: first-stage inflation begins
  double free_flight_s = 0;            // release to main first-stage inflation
  double min_alpha_total_deg = 180;    // eq. 32, between release and main first-stage inflation
  double min_alpha_total_time_s = -1;
  bool apex_forward = false;           // min_alpha_total_deg < 90
  bool main_inflation_reached = false;

  std::vector<RiserPeak> peak_tension;
  EventLog events;
  double wall_time_s = 0;
};

std::string_view outcomeName(Outcome o);

}  // namespace chutesim
