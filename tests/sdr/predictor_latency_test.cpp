// REQ-PRED-3: the release latency is accounted for by integrating it (paper III.C, step 1), not by
// tuning: the t = 0 point of the march is the state the start state reaches after exactly latency_s
// (whole steps plus one partial step), and a larger latency moves t_go earlier by the latency.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "chutesim/sdr/predictor_strategy.h"
#include "predictor_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

// A fine reference of "the start state integrated by exactly L": classical RK4 at a step that
// divides L exactly (L / n with n = 1000), so no partial step is involved.
RotState integrateBy(const VehicleModel& m, RotState s, double latency) {
  const int n = 1000;
  for (int i = 0; i < n; ++i) s = rk4Step(m, s, kQbar, kVinf, latency / n);
  return s;
}

double maxStateDiff(const RotState& a, const RotState& b) {
  return std::max({std::abs(std::remainder(a.alpha - b.alpha, 2.0 * kPi)), std::abs(a.beta - b.beta),
                   std::abs(a.wx - b.wx), std::abs(a.wy - b.wy), std::abs(a.wz - b.wz)});
}

const RotState kCoupled{140.0 * kDeg, 4.0 * kDeg, 0.2, 0.35, -0.1};

}  // namespace

TEST_CASE("REQ-PRED-3 predictor latency: the t = 0 point is the start integrated by exactly the latency") {
  for (const double latency : {0.0, 0.07, 0.073, 0.0049, 0.25}) {
    CAPTURE(latency);
    PredictorParams p = linearParams();
    p.latency_s = latency;
    Collected got;
    got.points.reserve(64);
    const Prediction pr = predict(p, kCoupled, kQbar, kVinf, 0.3, &collect, &got);
    REQUIRE(!got.points.empty());
    const PredictedPoint& first = got.points.front();
    CHECK(first.t_s == 0.0);
    const RotState ref = latency > 0 ? integrateBy(p.vehicle, kCoupled, latency) : kCoupled;
    const double diff = maxStateDiff(first.state, ref);
    MESSAGE("latency " << latency << " s: release state differs from the exact-latency reference by " << diff);
    // RK4 at 0.01 s over at most 0.25 s: ~1e-10 (REQ-PRED-2 measured 1e-8 over 5 s). Stopping at
    // a whole number of steps instead (0.07 for 0.073 s) would leave |x'| * 3 ms ~ 1e-3: the
    // 1e-8 bound separates the two by five orders.
    CHECK(diff < 1e-8);
    // energy_now is eq. 31 at that state.
    CHECK(pr.energy_now_J == rotationalEnergy(p.energy, kQbar, first.state.alpha, first.state.beta, first.state.wy,
                                              first.state.wz));
    CHECK(first.energy_J == pr.energy_now_J);
    // The march points follow at whole steps of the command time.
    for (std::size_t i = 1; i < got.points.size(); ++i) {
      CHECK(got.points[i].t_s == doctest::Approx(static_cast<double>(i) * p.step_s).epsilon(1e-12));
    }
    // 0.3 s of window is 30 steps, plus ceil(latency / step) steps for the latency.
    const int latency_steps = static_cast<int>(std::ceil(latency / p.step_s - 1e-9));
    CHECK(pr.steps == 30 + latency_steps);
    CHECK(got.points.size() == 31);
  }
}

TEST_CASE("REQ-PRED-3 predictor latency: a larger latency moves t_go earlier by the latency") {
  // The planar oscillation under one drogue (eq. 1 damping included), swinging down through the
  // hang angle: the global energy minimum of a 2.5 s window is the next alpha maximum (nearest
  // trim), about 1.8 s ahead; the one after it (~4 s) stays outside every window tried.
  PredictorParams p = linearParams();
  const RotState start{150.0 * kDeg, 0.0, 0.0, -0.3, 0.0};
  p.latency_s = 0.0;
  const Prediction p0 = predict(p, start, kQbar, kVinf, 2.5);
  REQUIRE(p0.t_go_s > 1.5);
  REQUIRE(p0.t_go_s < 2.1);
  for (const double latency : {0.02, 0.05, 0.07, 0.073, 0.1, 0.2, 0.5}) {
    CAPTURE(latency);
    p.latency_s = latency;
    // The window left after the command is unchanged, so only the minimum's time relative to the
    // command moves: the physical minimum is latency after the command.
    const Prediction pl = predict(p, start, kQbar, kVinf, 2.5);
    MESSAGE("latency " << latency << " s: t_go " << pl.t_go_s << " s (latency-free t_go " << p0.t_go_s << " s)");
    // Both t_go are on the 0.01 s grid of their own march; the physical minimum time is the same,
    // so t_go(L) = t_go(0) - L to within one step (each grid rounds by at most half a step).
    CHECK(std::abs(pl.t_go_s - (p0.t_go_s - latency)) <= p.step_s + 1e-12);
  }
}
