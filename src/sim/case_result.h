#pragma once
// What one run produces: the per-case metrics of the truth-model issue and the outcome.
#include <string>
#include <vector>

#include "core/vec.h"
#include "sim/event_log.h"

namespace chutesim {

enum class Outcome { kCompleted, kNumericFault, kTimedOut };

// A load peak of one riser in one part of its deployment.
struct LoadPeak {
  double tension_N = 0;     // the largest tension in that part (0: it never pulled)
  double time_s = -1;
  double qbar_Pa = 0;       // the capsule's (forebody's) dynamic pressure when a stage began
  double drag_area_m2 = 0;  // a stage's steady CdS (0 for the snatch)
  double speed_mps = 0;     // the snatch: the riser's opening speed as it reached its length
};

struct RiserPeak {
  std::string name;      // e.g. "drogue_1"
  double tension_N = 0;  // peak over the run
  double time_s = 0;     // when it occurred
  // The snatch: from the riser's first pull at its full length (a line's: with its ends at 99 % of
  // it) to the first trough of its tension down to half its peak (the pack or bag is up to speed)
  // or until it goes slack. Then the opening of each stage (one per stage of the parachute, in
  // order), as long as that stage is the canopy's.
  LoadPeak snatch;
  std::vector<LoadPeak> stages;
  std::vector<double> leg_peak_N;  // a bridled riser's: each leg's peak tension, in leg order (else empty)
};

// Riser contact (issue 7), per riser and zone of the capsule over the run.
struct ContactRecord {
  std::string riser;              // e.g. "main_2"
  std::string zone;               // e.g. "forward_bay_cover"
  double first_contact_s = -1;
  double contact_time_s = 0;      // total time any node of the riser touched the zone
  double peak_normal_N = 0;       // the largest normal force of the riser's nodes on the zone at once
  double peak_time_s = 0;
  double slide_m = 0;             // the riser's sliding over the zone: the integral of its nodes'
                                  // normal-force-weighted mean sliding speed
  double damage_J = 0;            // integral of friction force times sliding speed over its nodes
  bool loaded = false;            // peak_normal_N reached the riser's contact threshold
};

// One node of one riser on one zone, from first touch to last (contacts.csv).
struct ContactInterval {
  std::string riser;
  int node = 0;                   // 1 .. segments - 1, from the capsule's end
  std::string zone;
  double start_s = 0, end_s = 0;
  Vec3 point_m = Vec3::Zero();    // structural frame, where the normal force peaked
  double peak_normal_N = 0;
  double slide_m = 0;
  double damage_J = 0;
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
  // The release conditions over the open window, up to the command (the modified baseline's two,
  // paper III.B; the baseline's RSS condition alone): frames, frames on which the RSS condition, the
  // pitch condition and both held, and the first frame with both (s after window open, -1 never).
  long long sdr_window_frames = 0, sdr_rss_frames = 0, sdr_pitch_frames = 0, sdr_both_frames = 0;
  double sdr_first_both_s = -1;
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

  // The landing: the capsule's CG reaching the scene's surface_altitude, interpolated linearly
  // between the samples before and after that step to the crossing. Set only when `landed`.
  bool landed = false;
  double landing_time_s = -1;
  double landing_vertical_speed_mps = 0;    // inertial, positive downward
  double landing_horizontal_speed_mps = 0;  // inertial horizontal ground speed, magnitude
  double landing_x_m = 0, landing_y_m = 0;  // world East and North of the landing point

  std::vector<RiserPeak> peak_tension;
  std::vector<ContactRecord> contacts;            // empty without riser lines or without a touch
  std::vector<ContactInterval> contact_intervals;
  // Riser contact: a riser pressed on a zone at least as hard as its <line>'s contact_threshold;
  // every touch, however light, is in `contacts` and `contact_intervals`.
  bool riserContact() const;
  std::vector<std::string> contactZones() const;  // of loaded contacts: distinct, in the order first touched
  double peakContactForce() const;                // N, over every riser and zone
  double riserDamage() const;                     // J, the sum over every riser and zone
  EventLog events;
  double wall_time_s = 0;
};

std::string_view outcomeName(Outcome o);
// The zones of the loaded records: distinct, in the order first touched.
std::vector<std::string> loadedZones(const std::vector<ContactRecord>& records);

}  // namespace chutesim
