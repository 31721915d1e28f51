// REQ-MOD: the modified baseline of paper III.B: the RSS condition and the pitch-rate condition
// together, the pitch direction parameter, and the fallback to the RSS condition alone.
#include <doctest/doctest.h>

#include <cmath>

#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

struct Run {
  int release_frame = -1;
  Decision decision;
};

template <class MakeNav>
Run runUntilRelease(Strategy& s, int frames, MakeNav make) {
  Run run;
  for (int k = 0; k < frames; ++k) {
    const Decision d = s.step(make(k));
    if (d.release) {
      run.release_frame = k;
      run.decision = d;
      return run;
    }
  }
  return run;
}

}  // namespace

TEST_CASE("REQ-MOD-4: pitch percentage is -100 at the last minimum and +100 at the last maximum") {
  ModifiedStrategy s;
  NavState n = hangingState(0.0, 0.0);
  const double q[] = {0.0, 0.4, 0.0, -0.4, 0.0, 0.4, 0.2};  // max 0.4 (twice), min -0.4, now 0.2
  Decision d;
  for (double v : q) {
    n.q_radps = v;
    d = s.step(n);
  }
  CHECK(d.telemetry.pitch_pct == doctest::Approx(50.0).epsilon(1e-14));  // a few roundings
  n.q_radps = -0.4;
  d = s.step(n);
  CHECK(d.telemetry.pitch_pct == doctest::Approx(-100.0).epsilon(1e-14));
  ModifiedStrategy fresh;
  CHECK(fresh.step(n).telemetry.pitch_pct == -200.0);  // unknown before a maximum and a minimum
}

TEST_CASE("REQ-MOD-1: on a pure pitch oscillation only the high-alpha zero-rate approach releases") {
  // q = A sin(w t), alpha - alpha_hang = -(A/w) cos(w t). The RSS |q| falls below 35 % before every
  // zero of q; before w t = (2m+1) pi the pitch rate is positive and decreasing (alpha rising to
  // its maximum, the high-alpha side nearer trim); before w t = 2m pi it is negative and
  // increasing (the low side). The baseline takes the first; the modified waits for a decreasing one.
  const double omega = 2.0 * kPi / 2.18;
  const double amp = 0.3;
  // Window opens just before a low-side approach: w t_open = 4 pi - 0.6 rad (|sin| = 0.56 > 0.35).
  const double t_open = (4.0 * kPi - 0.6) / omega;
  auto make = [&](int k) { return pitchOscillation(k * kDt40Hz, amp, omega, t_open, t_open + 20.0); };
  BaselineStrategy base;
  ModifiedStrategy mod;
  const Run rb = runUntilRelease(base, 2000, make);
  const Run rm = runUntilRelease(mod, 2000, make);
  const double t_low = (4.0 * kPi - std::asin(0.35)) / omega;   // the baseline's crossing
  const double t_high = (5.0 * kPi - std::asin(0.35)) / omega;  // the next, high-side crossing
  // One frame: the sampled peak/trough shift of the 35 % level (see the baseline tests).
  CHECK(std::abs(rb.release_frame - static_cast<int>(std::ceil(t_low / kDt40Hz))) <= 1);
  CHECK(std::abs(rm.release_frame - static_cast<int>(std::ceil(t_high / kDt40Hz))) <= 1);
  CHECK(rm.decision.reason == ReleaseReason::kRssAndPitch);
  CHECK(rm.decision.telemetry.rss_condition);
  CHECK(rm.decision.telemetry.pitch_condition);
  // At release the pitch rate is positive and alpha above the hang angle (the high side).
  const NavState at = make(rm.release_frame);
  CHECK(at.q_radps > 0.0);
  CHECK(at.alpha_rad > kAlphaHang);
  const NavState at_base = make(rb.release_frame);
  CHECK(at_base.q_radps < 0.0);
  CHECK(at_base.alpha_rad < kAlphaHang);
}

TEST_CASE("REQ-MOD-1: the RSS condition alone does not release the modified strategy") {
  // Frames where the RSS condition holds but the pitch condition does not, inside the window and
  // before the fallback time: never a release.
  const double omega = 2.0 * kPi / 2.18;
  const double t_open = 1.0;
  ModifiedParams p;
  p.fallback_after_s = 100.0;  // out of the way
  ModifiedStrategy s(p);
  int rss_only = 0;
  for (int k = 0; k < 400; ++k) {
    // The window opens at 1 s; the first known falling RSS (before w t = 2 pi) is a low-side
    // approach (q < 0, increasing): the RSS condition holds there without the pitch condition.
    const Decision d = s.step(pitchOscillation(k * kDt40Hz, 0.3, omega, t_open, t_open + 20.0));
    if (d.telemetry.rss_condition && !d.telemetry.pitch_condition) {
      ++rss_only;
      CHECK_FALSE(d.release);
    }
    if (d.release) {
      CHECK(d.telemetry.pitch_condition);
      break;
    }
  }
  CHECK(rss_only > 0);
}

TEST_CASE("REQ-MOD-3: the pitch direction parameter selects the other zero-rate point") {
  const double omega = 2.0 * kPi / 2.18;
  const double amp = 0.3;
  const double t_open = (5.0 * kPi - 0.6) / omega;  // just before a high-side approach
  auto make = [&](int k) { return pitchOscillation(k * kDt40Hz, amp, omega, t_open, t_open + 20.0); };
  ModifiedParams inc;
  inc.direction = PitchDirection::kIncreasing;
  ModifiedStrategy s_inc(inc);
  ModifiedStrategy s_dec;  // the default
  CHECK(ModifiedParams{}.direction == PitchDirection::kDecreasing);  // src/sdr/README.md derivation
  const Run r_dec = runUntilRelease(s_dec, 2000, make);
  const Run r_inc = runUntilRelease(s_inc, 2000, make);
  const double t_high = (5.0 * kPi - std::asin(0.35)) / omega;
  const double t_low = (6.0 * kPi - std::asin(0.35)) / omega;
  CHECK(std::abs(r_dec.release_frame - static_cast<int>(std::ceil(t_high / kDt40Hz))) <= 1);  // as above
  CHECK(std::abs(r_inc.release_frame - static_cast<int>(std::ceil(t_low / kDt40Hz))) <= 1);
  CHECK(make(r_dec.release_frame).q_radps > 0.0);
  CHECK(make(r_inc.release_frame).q_radps < 0.0);
}

TEST_CASE("REQ-MOD-2: after fallback_after_s of open window the RSS condition alone releases") {
  // Pitch rate constant (no pitch extremum: the pitch condition never holds), yaw rate oscillating:
  // the RSS condition comes every half cycle, but only the fallback can release.
  const double omega = 2.0 * kPi / 2.18;
  const double t_open = 2.0;
  ModifiedParams p;
  p.fallback_after_s = 3.0;
  ModifiedStrategy s(p);
  int release_frame = -1;
  Decision at_release;
  bool rss_before_fallback = false;
  for (int k = 0; k < 1000 && release_frame < 0; ++k) {
    const double t = k * kDt40Hz;
    NavState n = hangingState(0.0, 0.3 * std::sin(omega * t));
    setWindow(n, t, t_open, t_open + 20.0);
    const Decision d = s.step(n);
    const bool fallback_time = n.window.open && n.window.time_since_open_s >= p.fallback_after_s;
    CHECK(((d.events & kEventFallback) != 0) == fallback_time);
    CHECK_FALSE(d.telemetry.pitch_condition);
    if (n.window.open && !fallback_time && d.telemetry.rss_condition) rss_before_fallback = true;
    if (d.release) {
      release_frame = k;
      at_release = d;
    }
  }
  CHECK(rss_before_fallback);  // the fallback is what made the difference
  REQUIRE(release_frame > 0);
  const double t_fb = t_open + p.fallback_after_s;
  const double t_expected = (std::ceil((omega * t_fb + std::asin(0.35)) / kPi) * kPi - std::asin(0.35)) / omega;
  // First falling crossing at or after the fallback time; one frame as in the baseline tests. If
  // the fallback time falls inside a triggering stretch, the release is at the fallback time.
  const bool inside = std::fabs(std::sin(omega * t_fb)) < 0.35;
  REQUIRE_FALSE(inside);
  CHECK(std::abs(release_frame - static_cast<int>(std::ceil(t_expected / kDt40Hz))) <= 1);
  CHECK(at_release.reason == ReleaseReason::kRssCondition);
  CHECK((at_release.events & kEventFallback) != 0);
}
