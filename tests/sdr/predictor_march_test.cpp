// REQ-PRED-11: the predictor's march takes its RK4 steps every march_step_s, a whole number of
// energy steps, and reads the states between by cubic Hermite interpolation (ride_march.h).
// Checked against the paper's march (an RK4 step per energy) and a fine integration: equal bit
// for bit at a stride of one, fourth order in the march step, and the same releases up to the
// energy error that order allows.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "chutesim/sdr/predictor_strategy.h"
#include "predictor_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

// A coupled swing under one drogue (pitch, yaw and roll all moving).
const RotState kSwing{150.0 * kDeg, 3.0 * kDeg, 0.05, 0.25, -0.08};
constexpr double kWindow_s = 5.0;  // the CPAS window's length (paper IV.A)

// The flight software's grid: energies every 25 ms (one 40 Hz frame), the paper vehicle's tables.
PredictorParams flightParams(double march_step_s) {
  PredictorParams p;
  p.vehicle = paperVehicle();
  p.energy = paperEnergy();
  p.step_s = 0.025;
  p.march_step_s = march_step_s;
  return p;
}

std::vector<PredictedPoint> trajectory(const PredictorParams& p, const RotState& start, Prediction* out = nullptr) {
  Collected got;
  const Prediction pr = predict(p, start, kQbar, kVinf, kWindow_s, &collect, &got);
  if (out != nullptr) *out = pr;
  return got.points;
}

// The largest energy difference between two trajectories on the same grid, relative to the
// largest energy of the reference.
double maxRelativeEnergyError(const std::vector<PredictedPoint>& a, const std::vector<PredictedPoint>& ref) {
  REQUIRE(a.size() == ref.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].t_s == doctest::Approx(ref[i].t_s).epsilon(1e-12));
    worst = std::max(worst, std::abs(a[i].energy_J - ref[i].energy_J));
    scale = std::max(scale, ref[i].energy_J);
  }
  return worst / scale;
}

}  // namespace

TEST_CASE("REQ-PRED-11 predictor march: a march step of one energy step is the paper's march, bit for bit") {
  PredictorParams p = flightParams(0.025);
  p.latency_s = 0.0;
  const std::vector<PredictedPoint> got = trajectory(p, kSwing);
  // The paper's march written out: an RK4 step per energy.
  RotState s = kSwing;
  REQUIRE(got.size() == 201);
  for (std::size_t k = 0; k < got.size(); ++k) {
    if (k > 0) s = rk4Step(p.vehicle, s, kQbar, kVinf, p.step_s);
    CHECK(got[k].state.alpha == s.alpha);
    CHECK(got[k].state.beta == s.beta);
    CHECK(got[k].state.wx == s.wx);
    CHECK(got[k].state.wy == s.wy);
    CHECK(got[k].state.wz == s.wz);
  }
  // A march step below the energy step, or not a number, is a stride of one as well.
  for (const double below : {0.01, std::nan("")}) {
    const std::vector<PredictedPoint> same = trajectory(flightParams(below), kSwing);
    const std::vector<PredictedPoint> paper = trajectory(flightParams(0.025), kSwing);
    CHECK(maxRelativeEnergyError(same, paper) == 0.0);
  }
}

TEST_CASE("REQ-PRED-11 predictor march: the energies against a fine march, fourth order in the march step") {
  // The reference: the paper's march at a step of 1/25 of the energy step (its own error is
  // (1/25)^4 of the paper's march at 25 ms, 1e-8 of the energies here).
  PredictorParams fine = flightParams(0.001);
  fine.step_s = 0.001;
  fine.max_steps = 10000;
  Collected all;
  (void)predict(fine, kSwing, kQbar, kVinf, kWindow_s, &collect, &all);
  std::vector<PredictedPoint> reference;
  for (std::size_t i = 0; i < all.points.size(); i += 25) reference.push_back(all.points[i]);
  double e[3];
  const double march[3] = {0.2, 0.1, 0.05};
  for (int i = 0; i < 3; ++i) e[i] = maxRelativeEnergyError(trajectory(flightParams(march[i]), kSwing), reference);
  const double paper = maxRelativeEnergyError(trajectory(flightParams(0.025), kSwing), reference);
  MESSAGE("largest energy error over the 5 s window, relative: march 0.2 s " << e[0] << ", 0.1 s " << e[1]
                                                                           << ", 0.05 s " << e[2] << ", paper's 0.025 s "
                                                                           << paper << "; ratios " << e[0] / e[1]
                                                                           << ", " << e[1] / e[2]);
  // Fourth order (RK4's global error and the Hermite interpolant's are both O(h^4)): halving the
  // march step cuts the error 16 times; 10..22 allows the higher-order terms and the tables' kinks
  // (the paper vehicle's Cm and Cn are piecewise linear, so the derivative has corners).
  CHECK(e[0] / e[1] > 10.0);
  CHECK(e[0] / e[1] < 22.0);
  CHECK(e[1] / e[2] > 10.0);
  CHECK(e[1] / e[2] < 22.0);
  // At the default march step (0.1 s) the energies are within 1e-3 of their size: the energy of a
  // navigated state is uncertain by more than that (a 0.1 deg attitude error alone moves the
  // potential term of eq. 31 by about 2 (0.1 / 20) = 1e-2 of a 20 deg swing's energy).
  CHECK(e[1] < 1e-3);
}

TEST_CASE("REQ-PRED-11 predictor march: the same releases as the paper's march, up to the energy error") {
  // A sweep of states along a swing: the decision to release now differs only where the energy
  // now and the window's minimum are within twice the march's energy error (then either choice is
  // within the error of the best).
  int differs = 0, tgo_equal = 0, releases = 0;
  constexpr int kStates = 400;
  for (int i = 0; i < kStates; ++i) {
    const double phase = 0.05 * i;
    const RotState s{(150.0 + 15.0 * std::sin(phase)) * kDeg, 3.0 * kDeg * std::cos(1.7 * phase),
                     0.05 * std::sin(0.6 * phase), 0.3 * std::cos(phase), 0.1 * std::sin(2.1 * phase)};
    Prediction fast{}, paper{};
    const std::vector<PredictedPoint> a = trajectory(flightParams(0.1), s, &fast);
    const std::vector<PredictedPoint> b = trajectory(flightParams(0.025), s, &paper);
    double err = 0;
    for (std::size_t k = 0; k < a.size(); ++k) err = std::max(err, std::abs(a[k].energy_J - b[k].energy_J));
    tgo_equal += fast.t_go_s == paper.t_go_s ? 1 : 0;
    releases += paper.t_go_s == 0.0 ? 1 : 0;
    // Whatever the march picks, its pick is within twice the error of the paper's minimum.
    const std::size_t pick = static_cast<std::size_t>(std::lround(fast.t_go_s / 0.025));
    CHECK(b[pick].energy_J <= paper.energy_min_J + 2.0 * err);
    if ((fast.t_go_s == 0.0) != (paper.t_go_s == 0.0)) {
      ++differs;
      CHECK(b[0].energy_J - paper.energy_min_J <= 2.0 * err);
    }
  }
  MESSAGE(kStates << " states: t_go equal in " << tgo_equal << ", the paper's march releases now in " << releases
                  << ", the decision differs in " << differs);
  // The sweep reaches both decisions, so the agreement above is not vacuous.
  CHECK(releases > 0);
  CHECK(releases < kStates);
  CHECK(tgo_equal > kStates / 2);
}

TEST_CASE("REQ-PRED-11 predictor march: RK4 steps are the latency's and one per march step, within max_steps") {
  PredictorParams p = flightParams(0.1);
  p.latency_s = 0.07;  // two whole steps of 25 ms and a partial one
  Prediction pr{};
  const std::vector<PredictedPoint> points = trajectory(p, kSwing, &pr);
  CHECK(points.size() == 201);
  CHECK(pr.steps == 3 + 50);  // 5 s in steps of 0.1 s
  CHECK_FALSE(pr.hit_limit);
  // A march step that is not a whole number of energy steps is rounded down (0.11 s -> 0.1 s).
  p.march_step_s = 0.11;
  CHECK(predict(p, kSwing, kQbar, kVinf, kWindow_s).steps == 3 + 50);
  // The bound counts energies (the march's grid), whatever the march step: 10 energies need 3
  // march steps of 4 energies.
  p.march_step_s = 0.1;
  p.max_steps = 10;
  const Prediction bounded = predict(p, kSwing, kQbar, kVinf, kWindow_s);
  CHECK(bounded.hit_limit);
  CHECK(bounded.steps == 2 + 1 + 3);
  // A march step longer than the bound is cut to it.
  p.march_step_s = 1.0;
  CHECK(predict(p, kSwing, kQbar, kVinf, kWindow_s).steps == 2 + 1 + 1);
}
