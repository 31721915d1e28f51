// REQ-PRED-4..8: the predictor as a strategy: no allocation per frame, bad input never releases,
// the release forced at window close, the bounded march, and the discreteness rule (release on the
// frame nearest the predicted minimum) in closed loop at 40 Hz and 5 Hz.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>

#include "counting_allocator.h"
#include "chutesim/sdr/predictor_strategy.h"
#include "predictor_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();


NavState navFrom(const RotState& s, double time_to_close, bool open = true) {
  NavState nav;
  nav.t_s = 100.0;
  nav.altitude_m = 2400.0;
  nav.alpha_rad = s.alpha;
  nav.beta_rad = s.beta;
  nav.p_radps = s.wx;
  nav.q_radps = s.wy;
  nav.r_radps = s.wz;
  nav.qbar_Pa = kQbar;
  nav.vinf_mps = kVinf;
  nav.window.open = open;
  nav.window.time_since_open_s = open ? 1.0 : 0.0;
  nav.window.time_to_close_s = time_to_close;
  return nav;
}

// Swinging up toward trim through the hang angle: the energy is falling now and its minimum is
// about a quarter period (~0.4 s) ahead.
const RotState kFalling{150.0 * kDeg, 0.0, 0.0, 0.2, 0.0};

}  // namespace

TEST_CASE("REQ-PRED-4 predictor: no heap allocation across thousands of frames") {
  // The strategy is built (and its parameters copied) before counting starts: construction may
  // allocate in principle; the frames must not.
  auto strategy = std::make_unique<PredictorStrategy>(linearParams());
  const std::size_t before = chutesim::test::allocationCount();
  int releases = 0, invalid = 0, steps = 0;
  for (int i = 0; i < 5000; ++i) {
    const double phase = 0.001 * i;
    RotState s{(140.0 + 20.0 * std::sin(7.0 * phase)) * kDeg, 5.0 * kDeg * std::cos(3.0 * phase),
               0.3 * std::sin(phase), 0.3 * std::cos(5.0 * phase), 0.2 * std::sin(2.0 * phase)};
    NavState nav = navFrom(s, 3.0 - std::fmod(0.025 * i, 3.0), i % 7 != 0);
    if (i % 11 == 0) nav.alpha_rad = kNaN;  // bad input frames take the other path
    const Decision d = strategy->step(nav);
    releases += d.release ? 1 : 0;
    invalid += (d.events & kEventInvalidInput) ? 1 : 0;
    steps += d.telemetry.predictor_steps;
  }
  const std::size_t after = chutesim::test::allocationCount();
  MESSAGE("5000 frames: " << steps << " RK4 steps, " << releases << " release commands, " << invalid
                          << " invalid frames, " << after - before << " allocations");
  CHECK(after == before);
  // The loop really exercised the predictor (so the zero above is not vacuous).
  CHECK(steps > 100000);
  CHECK(invalid > 0);
  // And predict() alone, without a sink.
  const PredictorParams p = linearParams();
  const std::size_t before2 = chutesim::test::allocationCount();
  for (int i = 0; i < 200; ++i) (void)predict(p, kFalling, kQbar, kVinf, 5.0);
  CHECK(chutesim::test::allocationCount() == before2);
}

TEST_CASE("REQ-PRED-5 predictor: NaN, infinite or out-of-range input never releases") {
  PredictorStrategy strategy(linearParams());
  // A frame that would otherwise release now: just at a minimum (shown first).
  const Prediction pr = predict(strategy.params(), kFalling, kQbar, kVinf, 3.0);
  RotState at_min = kFalling;
  {
    // March the state to its predicted minimum (t_go + latency ahead) so that t_go = 0 there.
    const double t = pr.t_go_s;
    const int n = static_cast<int>(std::lround(t / 0.001));
    for (int i = 0; i < n; ++i) at_min = rk4Step(strategy.params().vehicle, at_min, kQbar, kVinf, 0.001);
  }
  const Decision good = strategy.step(navFrom(at_min, 3.0));
  REQUIRE(good.release);
  REQUIRE(good.reason == ReleaseReason::kMinimumNow);
  // Each bad field in turn (traps stay on: the screen must come before any arithmetic on it).
  for (int field = 0; field < 14; ++field) {
    NavState nav = navFrom(at_min, 3.0);
    switch (field) {
      case 0: nav.alpha_rad = kNaN; break;
      case 1: nav.beta_rad = kNaN; break;
      case 2: nav.p_radps = kNaN; break;
      case 3: nav.q_radps = kInf; break;
      case 4: nav.r_radps = -kInf; break;
      case 5: nav.qbar_Pa = kNaN; break;
      case 6: nav.vinf_mps = kNaN; break;
      case 7: nav.window.time_to_close_s = kNaN; break;
      case 8: nav.alpha_rad = 7.0; break;          // outside [0, 2 pi)
      case 9: nav.beta_rad = 2.0; break;           // beyond 90 deg
      case 10: nav.qbar_Pa = -1.0; break;
      case 11: nav.q_radps = 25.0; break;          // above the 20 rad/s bound
      case 12: nav.vinf_mps = -5.0; break;
      case 13: nav.t_s = kNaN; break;
    }
    const Decision d = strategy.step(nav);
    CAPTURE(field);
    CHECK_FALSE(d.release);
    CHECK(d.reason == ReleaseReason::kNone);
    CHECK((d.events & kEventInvalidInput) != 0);
    CHECK(d.telemetry.t_go_s == -1.0);
    CHECK(d.telemetry.predictor_steps == 0);
  }
}

TEST_CASE("REQ-PRED-6 predictor: release forced on the last frame before the window closes") {
  const PredictorParams p = linearParams();  // period 0.025 s, step 0.01 s
  PredictorStrategy strategy(p);
  // Falling energy: the minimum is later than the window's end, so only the close forces it.
  const Decision last = strategy.step(navFrom(kFalling, 0.02));
  CHECK(last.release);
  CHECK(last.reason == ReleaseReason::kForcedAtClose);
  CHECK((last.events & kEventForcedAtClose) != 0);
  CHECK(last.telemetry.t_go_s == doctest::Approx(0.02));  // the window end: the minimum is beyond it
  // One frame earlier (more than a period left) it waits.
  const Decision earlier = strategy.step(navFrom(kFalling, 0.03));
  CHECK_FALSE(earlier.release);
  CHECK(earlier.events == kEventNone);
  // Exactly one period left is not yet the last frame (strategy.h: less than one frame left).
  CHECK_FALSE(strategy.step(navFrom(kFalling, p.period_s)).release);
  // Bad input on the last frame: still released, and reported.
  NavState bad = navFrom(kFalling, 0.01);
  bad.q_radps = kNaN;
  const Decision forced = strategy.step(bad);
  CHECK(forced.release);
  CHECK(forced.reason == ReleaseReason::kForcedAtClose);
  CHECK((forced.events & kEventForcedAtClose) != 0);
  CHECK((forced.events & kEventInvalidInput) != 0);
  // Window not open: nothing, whatever time_to_close says.
  const Decision closed = strategy.step(navFrom(kFalling, 0.01, false));
  CHECK_FALSE(closed.release);
  CHECK(closed.telemetry.predictor_steps == 0);
}

TEST_CASE("REQ-PRED-7 predictor: the march is bounded by max_steps and reports hitting it") {
  PredictorParams p = linearParams();
  p.max_steps = 10;
  const Prediction small = predict(p, kFalling, kQbar, kVinf, 3.0);
  CHECK(small.hit_limit);
  CHECK(small.steps == 7 + 10);  // 7 latency steps (0.07 s) + the bound
  // Through the strategy: the event, and the prediction is still used (t_go within the 0.1 s seen).
  PredictorStrategy bounded(p);
  const Decision d = bounded.step(navFrom(kFalling, 3.0));
  CHECK((d.events & kEventPredictorLimit) != 0);
  CHECK(d.telemetry.predictor_steps == 17);
  CHECK(d.telemetry.t_go_s <= 0.1 + 1e-12);
  // An absurd window (1e9 s) with the default bound: finite work, flagged.
  const PredictorParams q = linearParams();
  const Prediction huge = predict(q, kFalling, kQbar, kVinf, 1e9);
  CHECK(huge.hit_limit);
  CHECK(huge.steps == 7 + q.max_steps);
  // A latency longer than the bound is cut as well.
  p.latency_s = 1.0;
  const Prediction late = predict(p, kFalling, kQbar, kVinf, 0.05);
  CHECK(late.hit_limit);
  CHECK(late.steps == 10 + 5);
  // Within the bound no flag; the march stops at the last whole step inside the window.
  const Prediction fits = predict(q, kFalling, kQbar, kVinf, 0.035);
  CHECK_FALSE(fits.hit_limit);
  CHECK(fits.steps == 7 + 3);
  const Prediction none = predict(q, kFalling, kQbar, kVinf, 0.0);
  CHECK(none.steps == 7);
  CHECK(none.t_go_s == 0.0);
}

namespace {

struct LoopResult {
  bool released = false;
  double command_time_s = -1;   // release command time since window open
  double best_command_s = -1;   // the command time (continuous, fine grid) of the true minimum
  bool rule_held = true;        // every frame: release <=> t_go < period / 2
};

// Closed loop: the truth is the same simplified model integrated finely (1 ms) between frames, so
// the prediction is exact up to its grid and the test isolates the discreteness rule.
LoopResult closedLoop(double period_s, double window_s, const RotState& start) {
  PredictorParams p = linearParams();
  p.period_s = period_s;
  PredictorStrategy strategy(p);
  const double fine = 0.001;
  // The true minimum over command times [0, window): energy at the state latency later.
  LoopResult out;
  {
    RotState s = start;
    const int n_latency = static_cast<int>(std::lround(p.latency_s / fine));
    for (int i = 0; i < n_latency; ++i) s = rk4Step(p.vehicle, s, kQbar, kVinf, fine);
    double best = std::numeric_limits<double>::max();
    const int n = static_cast<int>(std::lround(window_s / fine));
    for (int i = 0; i < n; ++i) {
      const double e = rotationalEnergy(p.energy, kQbar, s.alpha, s.beta, s.wy, s.wz);
      if (e < best) {
        best = e;
        out.best_command_s = i * fine;
      }
      s = rk4Step(p.vehicle, s, kQbar, kVinf, fine);
    }
  }
  RotState truth = start;
  const int per_frame = static_cast<int>(std::lround(period_s / fine));
  const int frames = static_cast<int>(std::lround(window_s / period_s));
  for (int k = 0; k < frames; ++k) {
    const Decision d = strategy.step(navFrom(truth, window_s - k * period_s));
    const bool now = d.telemetry.t_go_s >= 0 && d.telemetry.t_go_s < 0.5 * period_s;
    if (d.release != now && d.reason != ReleaseReason::kForcedAtClose) out.rule_held = false;
    if (d.release) {
      out.released = true;
      out.command_time_s = k * period_s;
      break;
    }
    for (int i = 0; i < per_frame; ++i) truth = rk4Step(p.vehicle, truth, kQbar, kVinf, fine);
  }
  return out;
}

}  // namespace

TEST_CASE("REQ-PRED-8 predictor: release on the frame nearest the predicted minimum (40 Hz and 5 Hz)") {
  const RotState start{150.0 * kDeg, 2.0 * kDeg, 0.05, -0.3, 0.04};
  for (const double period : {0.025, 0.1, 0.2}) {
    CAPTURE(period);
    const LoopResult r = closedLoop(period, 3.0, start);
    MESSAGE("period " << period << " s: command at " << r.command_time_s << " s, best command time "
                      << r.best_command_s << " s, |difference| " << std::abs(r.command_time_s - r.best_command_s));
    CHECK(r.released);
    CHECK(r.rule_held);
    // The frame nearest the best command time: within half a period, plus the predictor's grid
    // (half a 0.01 s step) and the reference's 1 ms grid.
    CHECK(std::abs(r.command_time_s - r.best_command_s) <= 0.5 * period + 0.005 + 0.001 + 1e-9);
  }
}

TEST_CASE("REQ-PRED-8 predictor: no prediction and no release before the window opens") {
  PredictorStrategy strategy(linearParams());
  const Decision d = strategy.step(navFrom(kFalling, 0.0, false));
  CHECK_FALSE(d.release);
  CHECK(d.events == kEventNone);
  CHECK(d.telemetry.t_go_s == -1.0);
  CHECK(d.telemetry.predictor_steps == 0);
}
