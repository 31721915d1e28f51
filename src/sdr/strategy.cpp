// Input screening and the window-close rule shared by every release strategy (src/sdr/README.md,
// REQ-GEN-2 and REQ-GEN-3).
#include "chutesim/sdr/strategy.h"

#include <cmath>

#include "chutesim/math_constants.h"

namespace chutesim::sdr {
namespace {

constexpr double kMaxRate_radps = 20.0;   // no parachute ride spins faster; beyond it the nav is broken
constexpr double kMaxQbar_Pa = 1.0e6;     // far above any subsonic drogue ride
constexpr double kMaxSpeed_mps = 2000.0;  // far above any drogue deploy speed

// Finiteness is checked before any ordered comparison: an ordered comparison with a NaN raises
// FE_INVALID (the strict test main traps it), and a NaN must be reported, not trapped.
bool finite(double x) { return std::isfinite(x); }

bool inRange(double x, double lo, double hi) { return finite(x) && x >= lo && x <= hi; }

bool rateOk(double w_radps) { return finite(w_radps) && std::fabs(w_radps) < kMaxRate_radps; }

}  // namespace

bool navStateValid(const NavState& nav) {
  // Every field finite and inside the range the strategies assume (strategy.h).
  if (!finite(nav.t_s) || !finite(nav.altitude_m)) return false;
  if (!finite(nav.alpha_rad) || nav.alpha_rad < 0.0 || nav.alpha_rad >= kTwoPi) return false;
  if (!inRange(nav.beta_rad, -kHalfPi, kHalfPi)) return false;
  if (!rateOk(nav.p_radps) || !rateOk(nav.q_radps) || !rateOk(nav.r_radps)) return false;
  if (!inRange(nav.qbar_Pa, 0.0, kMaxQbar_Pa)) return false;
  if (!inRange(nav.vinf_mps, 0.0, kMaxSpeed_mps)) return false;
  return finite(nav.window.time_since_open_s) && finite(nav.window.time_to_close_s);
}

bool windowClosing(const NavState& nav, double period_s) {
  // The last frame before close: less than one frame period left. A non-finite time to close
  // cannot say that the close is near, so it does not force (the frame is reported invalid).
  if (!nav.window.open) return false;
  if (!finite(nav.window.time_to_close_s) || !finite(period_s)) return false;
  return nav.window.time_to_close_s < period_s;
}

bool screenFrame(const NavState& nav, Decision& d) {
  if (!navStateValid(nav)) {
    d.events |= kEventInvalidInput;
    return false;
  }
  d.telemetry.rss_rate_radps = std::sqrt(nav.q_radps * nav.q_radps + nav.r_radps * nav.r_radps);
  return true;
}

void applyForcedClose(const NavState& nav, double period_s, Decision& d) {
  if (!d.release && windowClosing(nav, period_s)) {
    d.release = true;
    d.reason = ReleaseReason::kForcedAtClose;
    d.events |= kEventForcedAtClose;
  }
}

const char* reasonName(ReleaseReason r) {
  switch (r) {
    case ReleaseReason::kNone: return "none";
    case ReleaseReason::kWindowOpen: return "window_open";
    case ReleaseReason::kRssCondition: return "rss_condition";
    case ReleaseReason::kRssAndPitch: return "rss_and_pitch";
    case ReleaseReason::kMinimumNow: return "minimum_now";
    case ReleaseReason::kBestOutcomeNow: return "best_outcome_now";
    case ReleaseReason::kForcedAtClose: return "forced_at_close";
  }
  return "unknown";
}

}  // namespace chutesim::sdr
