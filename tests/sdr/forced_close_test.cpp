// REQ-GEN-3: every strategy releases on the last frame before the window closes, whatever else.
#include <doctest/doctest.h>

#include <initializer_list>

#include <cmath>
#include <limits>

#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

// Steps a strategy through a window [t_open, t_close] with rates that never satisfy any condition
// (constant: no peak, no trough), and returns the first releasing frame.
int firstRelease(Strategy& s, double t_open, double t_close, bool invalid, Decision& at) {
  for (int k = 0; k < 10000; ++k) {
    const double t = k * kDt40Hz;
    NavState n = hangingState(0.02, 0.01);
    setWindow(n, t, t_open, t_close);
    if (invalid) n.q_radps = std::numeric_limits<double>::quiet_NaN();
    at = s.step(n);
    if (at.release) return k;
    if (t > t_close + 1.0) break;
  }
  return -1;
}

}  // namespace

TEST_CASE("REQ-GEN-3: baseline and modified are forced on the last frame before close") {
  // Close at 6.0125 s, between frames: the last frame before it is 6.000 s = frame 240, with
  // 12.5 ms (< 25 ms) left; frame 239 has 37.5 ms left.
  for (int which = 0; which < 2; ++which) {
    for (bool invalid : {false, true}) {
      CAPTURE(which);
      CAPTURE(invalid);
      BaselineStrategy base;
      ModifiedStrategy mod;
      Strategy& s = which == 0 ? static_cast<Strategy&>(base) : static_cast<Strategy&>(mod);
      Decision d;
      CHECK(firstRelease(s, 5.0, 6.0125, invalid, d) == 240);
      CHECK(d.reason == ReleaseReason::kForcedAtClose);
      CHECK((d.events & kEventForcedAtClose) != 0);
      CHECK(((d.events & kEventInvalidInput) != 0) == invalid);
    }
  }
}

TEST_CASE("REQ-GEN-3: a frame-aligned close is forced on the frame at the close time") {
  // Close on frame 240 exactly, reported open there with 0 s left (the nav_state convention of a
  // closed window interval): frame 239 has one full frame (25 ms, not less) left, frame 240 none.
  // Times from integer frame counts, so that "exactly one frame" is exact.
  for (int which = 0; which < 2; ++which) {
    CAPTURE(which);
    BaselineStrategy base;
    ModifiedStrategy mod;
    Strategy& s = which == 0 ? static_cast<Strategy&>(base) : static_cast<Strategy&>(mod);
    int released = -1;
    Decision d;
    for (int k = 200; k <= 240 && released < 0; ++k) {
      NavState n = hangingState(0.02, 0.01);
      n.window.open = true;
      n.window.time_since_open_s = (k - 200) * 0.025;
      n.window.time_to_close_s = (240 - k) * 0.025;
      d = s.step(n);
      if (d.release) released = k;
    }
    CHECK(released == 240);
    CHECK(d.reason == ReleaseReason::kForcedAtClose);
  }
}

TEST_CASE("REQ-GEN-3: the forced close follows the strategy's own period (10 Hz, 5 Hz)") {
  for (double period : {0.1, 0.2}) {
    CAPTURE(period);
    BaselineParams bp;
    bp.period_s = period;
    ModifiedParams mp;
    mp.period_s = period;
    BaselineStrategy base(bp);
    ModifiedStrategy mod(mp);
    for (Strategy* s : {static_cast<Strategy*>(&base), static_cast<Strategy*>(&mod)}) {
      NavState n = hangingState(0.02, 0.01);
      n.window.open = true;
      n.window.time_to_close_s = period * 1.01;  // a hair more than one frame: not yet
      CHECK_FALSE(s->step(n).release);
      n.window.time_to_close_s = period * 0.99;
      const Decision d = s->step(n);
      CHECK(d.release);
      CHECK(d.reason == ReleaseReason::kForcedAtClose);
    }
  }
}

TEST_CASE("REQ-GEN-3: a regular release on the closing frame keeps its own reason") {
  // The condition and the close on the same frame: the condition is reported (not forced).
  ModifiedParams p;
  p.fallback_after_s = 0.0;  // the RSS condition alone suffices
  const double q[] = {0.0, 1.0, 0.0, 1.0, 0.2};  // |q| peak 1, trough 0, peak 1, now 20 % falling
  Decision d;
  ModifiedStrategy s(p);
  for (double v : q) {
    NavState n = hangingState(v, 0.0);
    n.window.open = v == 0.2;
    n.window.time_to_close_s = 0.01;
    d = s.step(n);  // only the last frame is in the window
  }
  CHECK(d.release);
  CHECK(d.reason == ReleaseReason::kRssCondition);
  CHECK((d.events & kEventForcedAtClose) == 0);
  CHECK((d.events & kEventFallback) != 0);
}

TEST_CASE("REQ-TIME-1 REQ-GEN-3: the time strategy releases at open, forced if the frame is invalid") {
  for (bool invalid : {false, true}) {
    CAPTURE(invalid);
    TimeStrategy s;
    Decision d;
    // The window opens at 5 s = frame 200: the time strategy's release frame, and through its
    // open window also its forced release (it has no period to find the last frame).
    CHECK(firstRelease(s, 5.0, 6.0125, invalid, d) == 200);
    CHECK(d.reason == (invalid ? ReleaseReason::kForcedAtClose : ReleaseReason::kWindowOpen));
    CHECK(((d.events & kEventForcedAtClose) != 0) == invalid);
  }
}
