#pragma once
// What the flight software answers each frame: release now or keep waiting, why, the events of the
// frame, and telemetry for the recorder (the paper's figures 10, 12 and 15 are drawn from it).
#include <cstdint>

namespace chutesim::sdr {

// Event bits of one frame (several may be set).
enum EventBit : std::uint32_t {
  kEventNone = 0,
  kEventInvalidInput = 1u << 0,    // a NaN or out-of-range input: ignored this frame, never a release by itself
  kEventForcedAtClose = 1u << 1,   // the window is closing: release forced
  kEventFallback = 1u << 2,        // modified strategy: fallback to the baseline condition is active
  kEventPredictorLimit = 1u << 3,  // predictor: the march hit its step bound before the window end
};

enum class ReleaseReason : std::uint8_t {
  kNone,          // keep waiting
  kWindowOpen,    // time strategy
  kRssCondition,  // baseline (or modified after fallback)
  kRssAndPitch,   // modified: both conditions
  kMinimumNow,    // predictor: the minimum energy is now (t_go = 0)
  kBestOutcomeNow,  // robust: the release with the best predicted free flight is now
  kForcedAtClose, // every strategy, at window close
};

const char* reasonName(ReleaseReason r);

struct Telemetry {
  double rss_rate_radps = 0;   // sqrt(q^2 + r^2)
  double rss_pct = -1;         // baseline: 100 at the last peak, 0 at the last trough; -1 unknown
  double pitch_pct = -200;     // modified: -100 at the last minimum, 100 at the last maximum; -200 unknown
  bool rss_condition = false;
  bool pitch_condition = false;
  double t_go_s = -1;          // predictor: time to go to the minimum energy; -1 unknown
  double energy_now_J = -1;    // predictor: eq. 31 at the physical release state of a release now
  double energy_min_J = -1;    // predictor: the minimum over the rest of the window
  int predictor_steps = 0;     // predictor, robust: integration steps taken this frame
  double score_now_deg = -1;   // robust: min total AoA after a release commanded now (eq. 32)
  double score_best_deg = -1;  // robust: and after its best candidate (t_go_s ahead)
  // Which of the values above this frame computed (the numbers of the others mean nothing; the
  // recorder leaves their cells empty).
  bool rss_pct_known = false;
  bool pitch_pct_known = false;
  bool prediction_known = false;  // t_go_s, energy_now_J, energy_min_J
  bool t_go_known = false;        // t_go_s alone (robust: its best candidate, no energies)
  bool score_known = false;       // score_now_deg, score_best_deg
};

struct Decision {
  bool release = false;
  ReleaseReason reason = ReleaseReason::kNone;
  std::uint32_t events = kEventNone;
  Telemetry telemetry;
};

}  // namespace chutesim::sdr
