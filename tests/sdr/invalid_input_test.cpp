// REQ-GEN-2: a NaN, infinite or out-of-range input is reported (kEventInvalidInput), is not fed to
// any tracker, and never releases by itself; the forced close still applies (REQ-GEN-3).
#include <doctest/doctest.h>

#include <initializer_list>

#include <limits>

#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Bad frames, each spoiling one field of a state that would otherwise release (see below).
NavState spoil(NavState n, int which) {
  switch (which) {
    case 0: n.q_radps = kNaN; break;
    case 1: n.r_radps = kInf; break;
    case 2: n.p_radps = -kInf; break;
    case 3: n.q_radps = 25.0; break;        // above 20 rad/s
    case 4: n.alpha_rad = 7.0; break;       // beyond 2 pi
    case 5: n.beta_rad = -2.0; break;       // beyond -pi/2
    case 6: n.qbar_Pa = -1.0; break;
    case 7: n.vinf_mps = 1e300; break;
    case 8: n.altitude_m = kNaN; break;
    case 9: n.t_s = kInf; break;
    case 10: n.window.time_since_open_s = kNaN; break;
    case 11: n.alpha_rad = kNaN; break;
    default: n.q_radps = 1e300; break;      // finite, far out of range: must not overflow in sqrt
  }
  return n;
}
constexpr int kSpoils = 13;

// A history after which the next frame, q = 0.2 falling, satisfies every release condition of
// the baseline and the modified strategies (|q| peaks 1, troughs 0; q max 1, min -1).
void primeForRelease(Strategy& s) {
  const double q[] = {0.0, 0.5, 1.0, 0.5, 0.0, -0.5, -1.0, -0.5, 0.0, 0.5, 1.0, 0.6};
  for (double v : q) s.step(hangingState(v, 0.0));
}

NavState releasingFrame() {
  NavState n = hangingState(0.2, 0.0);
  n.window.open = true;
  n.window.time_since_open_s = 1.0;
  n.window.time_to_close_s = 4.0;
  return n;
}

}  // namespace

TEST_CASE("REQ-GEN-2: invalid input is an event and never releases by itself (baseline, modified)") {
  for (int which = 0; which < kSpoils; ++which) {
    CAPTURE(which);
    BaselineStrategy base;
    ModifiedStrategy mod;
    for (Strategy* s : {static_cast<Strategy*>(&base), static_cast<Strategy*>(&mod)}) {
      CAPTURE(s->name());
      primeForRelease(*s);
      const Decision bad = s->step(spoil(releasingFrame(), which));
      CHECK_FALSE(bad.release);
      CHECK(bad.reason == ReleaseReason::kNone);
      CHECK((bad.events & kEventInvalidInput) != 0);
      CHECK_FALSE(bad.telemetry.rss_condition);
      CHECK_FALSE(bad.telemetry.pitch_condition);
      // Telemetry stays the last valid frame's: the RSS rate 0.6 and its percentage 60 %.
      CHECK(bad.telemetry.rss_rate_radps == 0.6);
      CHECK(bad.telemetry.rss_pct == doctest::Approx(60.0).epsilon(1e-14));  // one rounding
      // The bad frame was not fed: the valid frame after it releases as if it never came.
      const Decision good = s->step(releasingFrame());
      CHECK(good.release);
      CHECK((good.events & kEventInvalidInput) == 0);
    }
  }
}

TEST_CASE("REQ-GEN-2: an invalid frame is not fed to the trackers") {
  // A spike the trackers would take as a peak: 1, 0 (trough), then an out-of-range 30 rad/s,
  // then 0.9, 0.5: if the spike were fed, the last peak would be 30 and 0.5 would read 1.7 %.
  BaselineStrategy s;
  const double q[] = {0.0, 1.0, 0.0};
  for (double v : q) s.step(hangingState(v, 0.0));
  s.step(hangingState(30.0, 0.0));
  s.step(hangingState(0.9, 0.0));
  s.step(hangingState(0.8, 0.0));
  const Decision d = s.step(hangingState(0.5, 0.0));
  CHECK(d.telemetry.rss_pct == doctest::Approx(50.0 / 0.9).epsilon(1e-14));  // one rounding
}

TEST_CASE("REQ-GEN-2: all-NaN frames throughout a window: no release until the forced close") {
  BaselineStrategy base;
  ModifiedStrategy mod;
  for (Strategy* s : {static_cast<Strategy*>(&base), static_cast<Strategy*>(&mod)}) {
    CAPTURE(s->name());
    int released = -1;
    Decision d;
    for (int k = 0; k < 100 && released < 0; ++k) {
      NavState n = hangingState(kNaN, kNaN);
      n.alpha_rad = kNaN;
      n.qbar_Pa = kNaN;
      n.window.open = true;
      n.window.time_since_open_s = k * 0.025;
      n.window.time_to_close_s = 2.0125 - k * 0.025;  // last frame before close: k = 80 (12.5 ms left)
      d = s->step(n);
      CHECK((d.events & kEventInvalidInput) != 0);
      if (d.release) released = k;
    }
    CHECK(released == 80);
    CHECK(d.reason == ReleaseReason::kForcedAtClose);
    CHECK(d.events == (kEventInvalidInput | kEventForcedAtClose));
  }
}

TEST_CASE("REQ-GEN-2: invalid frames with the window closed are reported and release nothing") {
  TimeStrategy t;
  BaselineStrategy b;
  ModifiedStrategy m;
  for (Strategy* s : {static_cast<Strategy*>(&t), static_cast<Strategy*>(&b), static_cast<Strategy*>(&m)}) {
    CAPTURE(s->name());
    for (int which = 0; which < kSpoils; ++which) {
      const Decision d = s->step(spoil(hangingState(0.1, 0.1), which));
      CHECK_FALSE(d.release);
      CHECK(d.events == kEventInvalidInput);
    }
  }
}
