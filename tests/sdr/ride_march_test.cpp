// REQ-ROB-4: the ride march of the robust strategy (sdr/ride_march.h). Its states at the candidate
// times, between the RK4 nodes by cubic Hermite interpolation, against a fine integration read at
// those exact times (RK4 itself is checked against an independent integrator by REQ-PRED-2); then
// the order: halving the step cuts the error about 16 times (RK4's global error and the
// interpolant's are both fourth order).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "predictor_test_support.h"
#include "sdr/ride_march.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

// A swing under the drogue, coupled in pitch, yaw and roll.
const RotState kStart{150.0 * kDeg, 3.0 * kDeg, 0.02, 12.0 * kDeg, -0.03};
constexpr int kCandidates = 64;     // every 0.1 s over 6.3 s, the longest window
constexpr double kSpacing = 0.1;

double maxError(const VehicleModel& m, double step_s) {
  int steps = 0;
  RideMarch march(m, kStart, kQbar, kVinf, step_s, &steps);
  RotState fine = kStart;
  constexpr double kFine = 0.0005;  // 1/300 of the step at 0.15 s: its error is (1/300)^4 of the march's
  double worst = 0;
  for (int k = 0; k < kCandidates; ++k) {
    if (k > 0) {
      for (int i = 0; i < static_cast<int>(std::lround(kSpacing / kFine)); ++i) fine = rk4Step(m, fine, kQbar, kVinf, kFine);
    }
    const RotState s = march.at(k * kSpacing);
    worst = std::max({worst, std::abs(s.alpha - fine.alpha), std::abs(s.beta - fine.beta), std::abs(s.wx - fine.wx),
                      std::abs(s.wy - fine.wy), std::abs(s.wz - fine.wz)});
  }
  // The march takes as many nodes as the last time needs, and no more.
  CHECK(steps == static_cast<int>(std::ceil((kCandidates - 1) * kSpacing / step_s - 1e-9)));
  return worst;
}

}  // namespace

TEST_CASE("REQ-ROB-4 ride march: the states at every candidate against a fine integration, fourth order") {
  const VehicleModel m = linearParams().vehicle;
  const double e30 = maxError(m, 0.3), e15 = maxError(m, 0.15), e075 = maxError(m, 0.075);
  MESSAGE("max state error over 6.3 s: h=0.3 " << e30 << ", h=0.15 " << e15 << ", h=0.075 " << e075 << "; ratios "
                                                << e30 / e15 << ", " << e15 / e075);
  // At the flight software's step (0.15 s, flight_software.cpp): RK4's global error is about C h^4
  // with C ~ w_n^5 t |x| / 120 ~ 3^5 * 6.3 * 0.3 / 120 ~ 4 (w_n ~ 2.8 rad/s under one drogue), i.e.
  // ~2e-3 at the window's far end; 1e-3 (rad, rad/s) holds it with the measured constant, and moves
  // a free-flight minimum by at most about 0.06 deg, far inside the navigated state's own error.
  CHECK(e15 < 1e-3);
  // Fourth order: 12..20 allows the higher-order terms still present at h = 0.3.
  CHECK(e30 / e15 > 12.0);
  CHECK(e30 / e15 < 20.0);
  CHECK(e15 / e075 > 12.0);
  CHECK(e15 / e075 < 20.0);
}

TEST_CASE("REQ-ROB-4 ride march: a node is read exactly, and alpha is interpolated across the wrap at 360 deg") {
  const VehicleModel m = linearParams().vehicle;
  int steps = 0;
  RideMarch march(m, kStart, kQbar, kVinf, 0.15, &steps);
  CHECK(march.at(0.0).alpha == kStart.alpha);
  const RotState node = rk4Step(m, rk4Step(m, kStart, kQbar, kVinf, 0.15), kQbar, kVinf, 0.15);
  const RotState at_node = march.at(0.3);
  CHECK(at_node.alpha == node.alpha);
  CHECK(at_node.wy == node.wy);
  CHECK(steps == 2);
  // A motion through alpha = 0 (= 360 deg) at a constant rate (no moments): alpha is linear in
  // time, which RK4 and the interpolant both reproduce to rounding; read between nodes, it stays
  // in [0, 2 pi) and continuous across the wrap.
  VehicleModel spin = m;
  spin.chute_drag_area_m2 = 0.0;
  spin.cm_alpha.n = 0;
  spin.cn_beta.n = 0;
  const RotState through{359.0 * kDeg, 0.0, 0.0, 40.0 * kDeg, 0.0};
  int n = 0;
  RideMarch wrap(spin, through, kQbar, kVinf, 0.15, &n);
  for (int k = 1; k <= 10; ++k) {
    CAPTURE(k);
    const double t = 0.05 * k;
    const RotState s = wrap.at(t);
    CHECK(s.alpha >= 0.0);
    CHECK(s.alpha < 2.0 * kPi);
    CHECK(std::abs(std::remainder(s.alpha - (through.alpha + through.wy * t), 2.0 * kPi)) < 1e-12);
  }
}
