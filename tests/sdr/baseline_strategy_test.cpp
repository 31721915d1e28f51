// REQ-BASE: the minimum-RSS-rate strategy of paper III.A on synthetic signals, with the trigger
// phase predicted from the signal itself.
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

// Steps the strategy on q = A sin(w t) (r = 0) at 40 Hz from t = 0 until it releases.
Run runPitchOscillation(Strategy& s, double amp, double omega, double t_open, double t_close) {
  Run run;
  const int frames = static_cast<int>(std::ceil(t_close / kDt40Hz)) + 1;
  for (int k = 0; k < frames; ++k) {
    const Decision d = s.step(pitchOscillation(k * kDt40Hz, amp, omega, t_open, t_close));
    if (d.release) {
      run.release_frame = k;
      run.decision = d;
      return run;
    }
  }
  return run;
}

// The first falling crossing of |sin(w t)| through `level` at or after t_open, among those
// preceded by a full half cycle (a peak and a trough of |q| already seen: n >= 2): |sin| falls
// through the level just before each zero w t = n pi, at w t = n pi - asin(level).
double fallingCrossing(double omega, double level, double t_open) {
  for (int n = 2; n < 1000; ++n) {
    const double t = (n * kPi - std::asin(level)) / omega;
    if (t >= t_open) return t;
  }
  return -1.0;
}

}  // namespace

TEST_CASE("REQ-BASE-1: the RSS of pitch and yaw rate is tracked and reported every frame") {
  BaselineStrategy s;
  NavState n = hangingState(0.3, -0.4);
  const Decision d = s.step(n);
  CHECK(d.telemetry.rss_rate_radps == doctest::Approx(0.5).epsilon(1e-15));  // 3-4-5; one rounding
  CHECK(d.telemetry.rss_pct == -1.0);
  CHECK_FALSE(d.telemetry.rss_condition);
  CHECK_FALSE(d.release);
  // Roll rate is not part of the RSS (paper III.A: pitch and yaw only).
  BaselineStrategy s2;
  NavState m = hangingState(0.3, -0.4);
  m.p_radps = 5.0;
  CHECK(s2.step(m).telemetry.rss_rate_radps == doctest::Approx(0.5).epsilon(1e-15));
}

TEST_CASE("REQ-BASE-3: commensurate pitch oscillation releases at the predicted frame exactly") {
  // Period 2 s = 80 frames: samples land on the peaks (|sin| = 1) and the zeros (|sin| ~ 1e-16),
  // so the tracked peak and trough are the true ones and the trigger level is 0.35 A exactly.
  // |sin(2 pi k / 80)| falls through 0.35 before k = 80 at k* = 80 - 40 asin(0.35) / pi = 75.45;
  // the first frame below it is 76 (|sin| = 0.309; frame 75 has 0.383).
  const double omega = 2.0 * kPi / 2.0;
  const double k_star = 80.0 - 40.0 * std::asin(0.35) / kPi;
  const int expected = static_cast<int>(std::ceil(k_star));
  REQUIRE(expected == 76);
  BaselineStrategy s;
  const Run run = runPitchOscillation(s, 0.25, omega, 70 * kDt40Hz, 5.0);
  CHECK(run.release_frame == expected);
  CHECK(run.decision.reason == ReleaseReason::kRssCondition);
  CHECK(run.decision.events == kEventNone);
  CHECK(run.decision.telemetry.rss_condition);
  CHECK(run.decision.telemetry.rss_pct < 35.0);
  CHECK(run.decision.telemetry.rss_pct >= 30.0);  // 100 sin(2 pi 4/80) = 30.9 %
}

TEST_CASE("REQ-BASE-3: the release comes when the falling RSS percentage first drops below 35 %") {
  struct Case {
    double period_s, amp_radps, t_open_s;
  };
  // The paper's 2.18 s drogue period and others not commensurate with the 40 Hz frame.
  const Case cases[] = {{2.18, 0.30, 3.0}, {2.18, 0.05, 7.3}, {1.7, 0.8, 2.05}, {3.1, 0.2, 4.4}};
  for (const Case& c : cases) {
    CAPTURE(c.period_s);
    CAPTURE(c.t_open_s);
    const double omega = 2.0 * kPi / c.period_s;
    const double t_star = fallingCrossing(omega, 0.35, c.t_open_s);
    REQUIRE(t_star > 0.0);
    // The window must not open inside a triggering stretch [t*, zero) of the previous half cycle.
    REQUIRE(std::fabs(std::sin(omega * c.t_open_s)) >= 0.35);
    const int expected = static_cast<int>(std::ceil(t_star / kDt40Hz));
    BaselineStrategy s;
    const Run run = runPitchOscillation(s, c.amp_radps, omega, c.t_open_s, c.t_open_s + 10.0);
    // One frame: the sampled peak is within half a frame of phase of the true one and the sampled
    // trough within half a frame of the zero, so the tracked 35 % level is 0.35 A shifted by at
    // most 0.65 A sin(w dt / 2); that moves the crossing by less than one frame at these periods.
    MESSAGE("period " << c.period_s << " s: release frame " << run.release_frame << ", predicted " << expected
                      << " (crossing at " << t_star << " s)");
    CHECK(std::abs(run.release_frame - expected) <= 1);
    CHECK(run.decision.reason == ReleaseReason::kRssCondition);
    // The phase: the release frame is on the falling side just before a zero of q, within the
    // 35 % band (|sin| < 0.35 plus the same sampling allowance).
    const double phase = std::fmod(omega * run.release_frame * kDt40Hz, kPi);
    CHECK(phase > kPi - std::asin(0.35) - omega * kDt40Hz);
    CHECK(phase < kPi);
  }
}

TEST_CASE("REQ-BASE-2: no release before both a peak and a trough of the RSS rate are known") {
  // Window open from t = 0 on a rising-then-falling start: the first fall below 35 % (before the
  // first zero of q at w t = pi) has no trough yet, so the release waits a half cycle, to n = 2.
  const double omega = 2.0 * kPi / 2.18;
  BaselineStrategy s;
  const Run run = runPitchOscillation(s, 0.3, omega, 0.0, 10.0);
  const double t_first = (kPi - std::asin(0.35)) / omega;
  const double t_second = (2.0 * kPi - std::asin(0.35)) / omega;
  CHECK(run.release_frame * kDt40Hz > t_first + 0.5);
  CHECK(std::abs(run.release_frame - static_cast<int>(std::ceil(t_second / kDt40Hz))) <= 1);  // as above
}

TEST_CASE("REQ-BASE-2: the RSS condition needs the percentage decreasing, not only low") {
  // Rising out of a trough the percentage passes 0..35 % increasing: no release there.
  BaselineStrategy s;
  const double rss[] = {0.0, 1.0, 0.0, 0.1, 0.2, 0.3};
  for (double v : rss) {
    CAPTURE(v);
    NavState n = hangingState(v, 0.0);
    n.window.open = true;
    n.window.time_to_close_s = 5.0;
    const Decision d = s.step(n);
    CHECK_FALSE(d.release);
    CHECK_FALSE(d.telemetry.rss_condition);
  }
}

TEST_CASE("REQ-BASE-4: the trigger percentage is a parameter") {
  // A higher trigger releases earlier on the same falling half cycle.
  const double omega = 2.0 * kPi / 2.18;
  BaselineParams early;
  early.trigger_pct = 70.0;
  BaselineStrategy s_early(early);
  BaselineStrategy s_default;
  const Run r_early = runPitchOscillation(s_early, 0.3, omega, 3.0, 13.0);
  const Run r_default = runPitchOscillation(s_default, 0.3, omega, 3.0, 13.0);
  const double t70 = fallingCrossing(omega, 0.70, 3.0);
  CHECK(std::abs(r_early.release_frame - static_cast<int>(std::ceil(t70 / kDt40Hz))) <= 1);  // as above
  CHECK(r_early.release_frame < r_default.release_frame);
}

TEST_CASE("REQ-BASE-3: no release while the window is closed, whatever the RSS condition") {
  const double omega = 2.0 * kPi / 2.18;
  BaselineStrategy s;
  int condition_frames = 0;
  for (int k = 0; k < 400; ++k) {
    const Decision d = s.step(pitchOscillation(k * kDt40Hz, 0.3, omega, 100.0, 110.0));
    condition_frames += d.telemetry.rss_condition ? 1 : 0;
    CHECK_FALSE(d.release);
  }
  CHECK(condition_frames > 10);  // the condition did hold, repeatedly
}

TEST_CASE("REQ-GEN-5: reset forgets the tracked history (a new case)") {
  const double omega = 2.0 * kPi / 2.18;
  BaselineStrategy s;
  for (int k = 0; k < 200; ++k) s.step(pitchOscillation(k * kDt40Hz, 0.3, omega, 100.0, 110.0));
  s.reset();
  // Straight after reset a low, falling RSS has no peak or trough: unknown percentage.
  NavState a = hangingState(0.2, 0.0);
  a.window.open = true;
  a.window.time_to_close_s = 5.0;
  s.step(a);
  NavState b = a;
  b.q_radps = 0.01;
  const Decision d = s.step(b);
  CHECK(d.telemetry.rss_pct == -1.0);
  CHECK_FALSE(d.release);
}
