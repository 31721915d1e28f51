// REQ-ROB: the robust strategy (sdr/robust_strategy.h). Its free-flight score against a closed form
// and an independent fine integration, its choice of the best candidate, the decision's MC/DC, the
// flight-software rules (bad input, forced close, no allocation).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "counting_allocator.h"
#include "strict_test.h"
#include "predictor_test_support.h"
#include "chutesim/sdr/robust_strategy.h"
#include "sdr/free_flight_score.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The linear vehicle of the predictor tests (trim 165 deg, paper II.A slopes), no damping table.
RobustParams linearRobust() {
  RobustParams p;
  p.vehicle = linearParams().vehicle;
  p.period_s = 0.025;
  return p;
}

VehicleModel withoutDrogue(VehicleModel m) {
  m.chute_drag_area_m2 = 0.0;
  return m;
}

NavState navAt(double alpha_deg, double q_dps, double window_left_s, bool open = true) {
  NavState n;
  n.t_s = 10.0;
  n.altitude_m = 2400.0;
  n.alpha_rad = alpha_deg * kDeg;
  n.q_radps = q_dps * kDeg;
  n.qbar_Pa = kQbar;
  n.vinf_mps = kVinf;
  n.window.open = open;
  n.window.time_since_open_s = open ? 1.0 : 0.0;
  n.window.time_to_close_s = open ? window_left_s : 0.0;
  return n;
}

// Explicit midpoint at a tiny step: an integrator independent of the strategy's RK4.
double fineMinAlphaTotalDeg(const VehicleModel& m, RotState s, double horizon_s) {
  const double h = 1e-4;
  double lowest = 1e9;
  const int n = static_cast<int>(std::lround(horizon_s / h));
  for (int i = 0; i <= n; ++i) {
    lowest = std::min(lowest, std::acos(std::cos(s.alpha) * std::cos(s.beta)) / kDeg);
    const RotState k1 = derivative(m, s, kQbar, kVinf);
    const RotState mid{s.alpha + 0.5 * h * k1.alpha, s.beta + 0.5 * h * k1.beta, s.wx + 0.5 * h * k1.wx,
                       s.wy + 0.5 * h * k1.wy, s.wz + 0.5 * h * k1.wz};
    const RotState k2 = derivative(m, mid, kQbar, kVinf);
    s = RotState{s.alpha + h * k2.alpha, s.beta + h * k2.beta, s.wx + h * k2.wx, s.wy + h * k2.wy, s.wz + h * k2.wz};
  }
  return lowest;
}

}  // namespace

TEST_CASE("REQ-ROB-5 robust: the free-flight score is the closed-form minimum of an undamped swing") {
  // Free flight about the 165 deg trim with the linear Cm slope, in the pitch plane (no yaw moment
  // at zero sideslip, so beta stays 0 and the total angle is alpha): alpha = 165 - A cos(w t) from
  // rest at 165 + A, so the smallest total AoA is 165 - A, reached half a period on.
  VehicleModel free = withoutDrogue(linearParams().vehicle);
  free.cn_beta.y[0] = -0.107 * free.cn_beta.x[0];
  free.cn_beta.y[1] = -0.107 * free.cn_beta.x[1];
  const double w = std::sqrt(0.111 * kQbar * 19.87 * 5.03 / 21000.0);  // 1.1 rad/s, period 5.7 s
  const double horizon = kPi / w + 0.2;
  for (const double amplitude : {5.0, 10.0, 14.0}) {
    CAPTURE(amplitude);
    const RotState start{(165.0 + amplitude) * kDeg, 0.0, 0.0, 0.0, 0.0};
    // At the flight step (11 steps of 0.28 s over the horizon, w h = 0.3): the cubic interpolant's
    // error near the minimum is at most h^4 / 384 |f''''| = (w h)^4 / 384 A = 2e-5 A, and RK4's
    // amplitude error n (w h)^6 / 144 = 5e-5 A; 2e-4 A holds both with margin. A step ten times
    // finer agrees to 1e-6 A (the same terms, 1e4 and 1e6 times smaller).
    const double score = freeFlightMinAlphaTotalDeg(free, start, kQbar, kVinf, horizon, 0.3);
    CHECK(std::abs(score - (165.0 - amplitude)) <= 2e-4 * amplitude);
    CHECK(std::abs(freeFlightMinAlphaTotalDeg(free, start, kQbar, kVinf, horizon, 0.03) - (165.0 - amplitude)) <=
          1e-6 * amplitude);
  }
}

TEST_CASE("REQ-ROB-5 robust: the free-flight score against an independent fine integration, with damping and sideslip") {
  VehicleModel m = withoutDrogue(linearParams().vehicle);
  // A Cmq table that damps near the trim and drives the swing near 140 deg (the spike's sign).
  m.cmq_alpha_total.n = 3;
  m.cmq_alpha_total.x[0] = 120.0 * kDeg;
  m.cmq_alpha_total.x[1] = 150.0 * kDeg;
  m.cmq_alpha_total.x[2] = 180.0 * kDeg;
  m.cmq_alpha_total.y[0] = 0.3;
  m.cmq_alpha_total.y[1] = -0.2;
  m.cmq_alpha_total.y[2] = -0.4;
  for (const double q_dps : {-12.0, 0.0, 9.0}) {
    CAPTURE(q_dps);
    const RotState start{150.0 * kDeg, 4.0 * kDeg, 0.02, q_dps * kDeg, 0.05};
    const double fine = fineMinAlphaTotalDeg(m, start, 3.0);
    // RK4 at the flight step (0.3 s) with the cubic interpolant's minimum against the midpoint
    // rule at 0.1 ms sampled at every step. Both are fourth order on a smooth right-hand side (the
    // case above: 2e-4 A); the damping table's kinks lower the order where the swing crosses a node
    // (150 deg here). 0.01 deg bounds that: on the vehicle's own tables the measured worst over a
    // window of candidates is 6e-3 deg (src/sdr/README.md, REQ-ROB-5).
    const double score = freeFlightMinAlphaTotalDeg(m, start, kQbar, kVinf, 3.0, 0.3);
    CHECK(std::abs(score - fine) <= 0.01);
  }
}

TEST_CASE("REQ-ROB-1 robust: the best candidate is the release whose free flight stays farthest from apex forward") {
  // Hanging under the drogue and swinging: releasing at the swing's heat-shield-forward extreme
  // (alpha above the trim, about to swing back through it) leaves the largest free-flight minimum.
  const RobustParams p = linearRobust();
  const VehicleModel free = withoutDrogue(p.vehicle);
  const RotState start{150.0 * kDeg, 0.0, 0.0, 15.0 * kDeg, 0.0};
  const RobustPrediction pr = predictRobust(p, free, start, kQbar, kVinf, 4.0);
  REQUIRE(pr.candidates == 41);  // now and every 0.1 s to the window's end
  CHECK(pr.score_best_deg >= pr.score_now_deg);
  // An independent search: every candidate scored in full, on its own, its release state the ride
  // from the start integrated by its command time plus the latency in 0.005 s steps (not the
  // strategy's march of 0.15 s steps read between nodes). The march's states agree within 1e-3
  // (rad, rad/s; ride_march_test.cpp), which moves a score by at most about 0.06 deg.
  double best = -1, second = -1, t_best = -1;
  for (int k = 0; k <= 40; ++k) {
    RotState release = start;
    const int n = static_cast<int>(std::lround((0.1 * k + p.latency_s) / 0.005));
    for (int i = 0; i < n; ++i) release = rk4Step(p.vehicle, release, kQbar, kVinf, 0.005);
    const double score = freeFlightMinAlphaTotalDeg(free, release, kQbar, kVinf, p.free_flight_s, p.free_step_s);
    if (score > best) {
      second = best;
      best = score;
      t_best = 0.1 * k;
    } else {
      second = std::max(second, score);
    }
  }
  REQUIRE(best - second > 0.12);  // a clear best, so the two marches cannot swap the choice
  CHECK(std::abs(pr.score_best_deg - best) <= 0.06);
  CHECK(pr.t_best_s == doctest::Approx(t_best).epsilon(1e-12));
}

TEST_CASE("REQ-ROB-4 robust: branch and bound and the hint change the work, never the choice") {
  const RobustParams p = linearRobust();
  const VehicleModel free = withoutDrogue(p.vehicle);
  for (const double q_dps : {-20.0, -5.0, 3.0, 15.0}) {
    CAPTURE(q_dps);
    const RotState start{152.0 * kDeg, 2.0 * kDeg, 0.01, q_dps * kDeg, -0.03};
    const RobustPrediction plain = predictRobust(p, free, start, kQbar, kVinf, 4.0);
    int full_steps = 0;  // every candidate's horizon in full, for comparison
    for (int k = 0; k < plain.candidates; ++k) full_steps += static_cast<int>(std::lround(p.free_flight_s / p.free_step_s));
    CHECK(plain.steps < full_steps);
    for (const double hint : {-1.0, 0.0, 0.3, plain.t_best_s, 2.6, 9.0}) {
      CAPTURE(hint);
      const RobustPrediction hinted = predictRobust(p, free, start, kQbar, kVinf, 4.0, hint);
      CHECK(hinted.t_best_s == plain.t_best_s);
      CHECK(hinted.score_best_deg == plain.score_best_deg);
      CHECK(hinted.score_now_deg == plain.score_now_deg);
      if (hint == plain.t_best_s) CHECK(hinted.steps <= plain.steps);
    }
  }
}

TEST_CASE("REQ-ROB-1 REQ-ROB-2 REQ-ROB-3 REQ-GEN-2 REQ-GEN-3: MC/DC of the robust decision") {
  // Conditions: valid input (V), window open (W), best candidate now (N), window closing (C).
  // release = V and W and N, or C. Each row flips one condition of its pair and flips the outcome.
  const RobustParams p = linearRobust();
  RobustStrategy s(p);
  // Find a state whose best candidate is now, and one whose best candidate is later, from the model.
  NavState now_state, later_state;
  bool have_now = false, have_later = false;
  for (int q = -30; q <= 30 && !(have_now && have_later); ++q) {
    const NavState n = navAt(150.0, q, 3.0);
    const Decision d = s.step(n);
    if (d.release && !have_now) {
      now_state = n;
      have_now = true;
    }
    if (!d.release && d.telemetry.t_go_s > 0.5 && !have_later) {
      later_state = n;
      have_later = true;
    }
  }
  REQUIRE(have_now);
  REQUIRE(have_later);
  struct Row {
    const char* flips;
    NavState nav;
    bool release;
    ReleaseReason reason;
    std::uint32_t events;
  };
  NavState invalid = now_state;
  invalid.q_radps = kNaN;
  NavState closed = now_state;
  closed.window.open = false;
  closed.window.time_to_close_s = 0.0;
  NavState closing_later = later_state;
  closing_later.window.time_to_close_s = 0.01;
  NavState closing_invalid = closing_later;
  closing_invalid.q_radps = kNaN;
  const std::vector<Row> rows = {
      {"(reference: V W N, not C)", now_state, true, ReleaseReason::kBestOutcomeNow, kEventNone},
      {"N: best candidate later", later_state, false, ReleaseReason::kNone, kEventNone},
      {"V: invalid input", invalid, false, ReleaseReason::kNone, kEventInvalidInput},
      {"W: window not open", closed, false, ReleaseReason::kNone, kEventNone},
      // With less than a frame left the only candidate is now, so valid input always gives N: the
      // close shows its own effect against invalid input (the pair of the row above).
      {"C: closing, invalid input (pair: V)", closing_invalid, true, ReleaseReason::kForcedAtClose,
       kEventForcedAtClose | kEventInvalidInput},
      {"N on the last frame: the best reachable release is now", closing_later, true, ReleaseReason::kBestOutcomeNow,
       kEventNone},
  };
  for (const Row& r : rows) {
    const std::string flips = r.flips;
    CAPTURE(flips);
    const Decision d = s.step(r.nav);
    CHECK(d.release == r.release);
    CHECK(d.reason == r.reason);
    CHECK(d.events == r.events);
  }
  // Out of the window nothing is searched.
  CHECK(s.step(closed).telemetry.predictor_steps == 0);
}

TEST_CASE("REQ-ROB-4 robust: no heap allocation across thousands of frames, and the candidates stay bounded") {
  RobustParams p = linearRobust();
  p.max_candidates = 8;
  RobustStrategy s(p);
  const std::size_t before = chutesim::test::allocationCount();
  int releases = 0, worst_candidates_steps = 0;
  for (int k = 0; k < 2000; ++k) {
    NavState n = navAt(150.0 + 10.0 * std::sin(0.05 * k), 12.0 * std::cos(0.05 * k), 6.0 - 0.003 * k, k % 400 > 50);
    if (k % 97 == 0) n.q_radps = kNaN;
    const Decision d = s.step(n);
    releases += d.release ? 1 : 0;
    worst_candidates_steps = std::max(worst_candidates_steps, d.telemetry.predictor_steps);
  }
  CHECK(chutesim::test::allocationCount() - before == 0);
  CHECK(releases > 0);
  // 8 candidates at most: 3 latency steps, 7 x 4 ride steps and 8 x 29 free-flight steps.
  CHECK(worst_candidates_steps <= 3 + 7 * 4 + 8 * 29);
  CHECK(worst_candidates_steps > 0);
}

TEST_CASE("REQ-ROB-2 robust: a prediction that is not a number never releases by itself") {
  RobustParams p = linearRobust();
  p.vehicle.cm_alpha.y[0] = kNaN;  // a corrupt table: every prediction is NaN
  p.vehicle.cm_alpha.y[1] = kNaN;
  RobustStrategy s(p);
  // The NaNs are compared on their way through (the test binary traps invalid operations; flight
  // code would run on): the point here is the decision.
  Decision d, last;
  chutesim::test::withoutFpTraps([&] {
    d = s.step(navAt(150.0, 5.0, 3.0));
    last = s.step(navAt(150.0, 5.0, 0.01));
  });
  CHECK_FALSE(d.release);
  CHECK(d.reason == ReleaseReason::kNone);
  // The close still forces it.
  CHECK(last.release);
  CHECK(last.reason == ReleaseReason::kForcedAtClose);
}
