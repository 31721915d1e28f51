// REQ-ROB-6: the air-data bias estimate of section IV.C (sdr/air_data_bias.h): the hang attitude
// it is measured against, the estimate of a steady bias under a swing, and the robust strategy's
// prediction with it.
#include <doctest/doctest.h>

#include <cmath>

#include "predictor_test_support.h"
#include "sdr/air_data_bias.h"
#include "sdr/robust_strategy.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

NavState navFrame(double t_s, double alpha_rad, double beta_rad) {
  NavState n;
  n.t_s = t_s;
  n.alpha_rad = alpha_rad;
  n.beta_rad = beta_rad;
  n.qbar_Pa = kQbar;
  n.vinf_mps = kVinf;
  return n;
}

}  // namespace

TEST_CASE("REQ-ROB-6 hang attitude: the free trim without a chute, and a balance of every moment with one") {
  // Without the chute the balance is the static trim: Cm = 0 at 165 deg, Cn = 0 at 0.295 deg.
  VehicleModel free = linearParams().vehicle;
  free.chute_drag_area_m2 = 0.0;
  const RotState trim = hangAttitude(free, 160.0 * kDeg, kQbar, kVinf);
  CHECK(trim.alpha / kDeg == doctest::Approx(165.0).epsilon(1e-9));
  CHECK(trim.beta / kDeg == doctest::Approx(0.295).epsilon(1e-9));
  // Under the drogue (attach arm below the CG axis, eq. 11-12) the hang moves off the trim, and
  // there the pitch and yaw moments balance (the derivative of the rates is zero).
  const VehicleModel m = linearParams().vehicle;
  const RotState hang = hangAttitude(m, 160.0 * kDeg, kQbar, kVinf);
  CHECK(std::abs(hang.alpha / kDeg - 165.0) > 1.0);
  const RotState d = derivative(m, hang, kQbar, kVinf);
  CHECK(std::abs(d.wy) < 1e-9);
  CHECK(std::abs(d.wz) < 1e-9);
  // No balance within 20 deg of the guess: the guess comes back.
  CHECK(hangAttitude(free, 100.0 * kDeg, kQbar, kVinf).alpha == 100.0 * kDeg);
}

TEST_CASE("REQ-ROB-6 air-data bias: a steady bias under a swing, estimated once settled") {
  AirDataBiasParams p;
  p.hang_alpha_rad = 150.0 * kDeg;
  p.hang_beta_rad = -2.0 * kDeg;
  p.period_s = 0.025;
  AirDataBias bias(p);
  const double bias_alpha = -6.0 * kDeg, bias_beta = 1.5 * kDeg;
  const double amplitude = 10.0 * kDeg, w = 2.8;  // a swing under the drogues
  int frames = 0;
  for (double t = 0.0; t < 40.0; t += p.period_s, ++frames) {
    if (t < p.settle_s - 1e-9) {
      CHECK_FALSE(bias.known());
      CHECK(bias.alphaBias() == 0.0);
    }
    bias.update(navFrame(t, p.hang_alpha_rad + bias_alpha + amplitude * std::sin(w * t),
                         p.hang_beta_rad + bias_beta + 0.5 * amplitude * std::cos(1.1 * w * t)));
  }
  REQUIRE(bias.known());
  // The two-stage average's ripple is the swing's amplitude over (w tau)^2 = 10 deg / 196 =
  // 0.05 deg; its start-up transient (from the first frame, a swing's extreme at most) has decayed
  // by 40 s as (1 + t / tau) exp(-t / tau) = 3e-3, 0.03 deg. 0.1 deg holds both.
  CHECK(std::abs(bias.alphaBias() - bias_alpha) / kDeg < 0.1);
  CHECK(std::abs(bias.betaBias() - bias_beta) / kDeg < 0.1);
  bias.reset();
  CHECK_FALSE(bias.known());
  CHECK(bias.alphaBias() == 0.0);
}

TEST_CASE("REQ-ROB-6 robust: a steady air-data bias, once estimated, leaves the prediction of the unbiased ride") {
  // The same swing seen through biased air data: with the correction the strategy predicts as it
  // would from the true angles; without it, from the biased ones.
  RobustParams p;
  p.vehicle = linearParams().vehicle;
  const RotState hang = hangAttitude(p.vehicle, 160.0 * kDeg, kQbar, kVinf);
  p.air_data.hang_alpha_rad = hang.alpha;
  p.air_data.hang_beta_rad = hang.beta;
  const double bias_alpha = 5.0 * kDeg;
  RobustParams plain = p;
  plain.correct_air_data = false;
  RobustStrategy corrected(p), uncorrected(plain), truth(plain);
  // 30 s of a swing about the hang attitude (the frames before the window), then one frame in it.
  const double amplitude = 8.0 * kDeg, w = 2.8;
  double t = 0.0;
  for (; t < 30.0; t += p.period_s) {
    NavState n = navFrame(t, hang.alpha + amplitude * std::sin(w * t), hang.beta);
    n.q_radps = amplitude * w * std::cos(w * t);
    truth.step(n);
    n.alpha_rad += bias_alpha;
    corrected.step(n);
    uncorrected.step(n);
  }
  NavState n = navFrame(t, hang.alpha + amplitude * std::sin(w * t), hang.beta);
  n.q_radps = amplitude * w * std::cos(w * t);
  n.window.open = true;
  n.window.time_since_open_s = 0.5;
  n.window.time_to_close_s = 4.0;
  const Decision from_truth = truth.step(n);
  n.alpha_rad += bias_alpha;
  const Decision from_corrected = corrected.step(n);
  const Decision from_uncorrected = uncorrected.step(n);
  // The estimate is within 0.1 deg of the bias (above), a small fraction of the swing: the best
  // candidate is the same, where the uncorrected strategy chooses another.
  CHECK(from_corrected.telemetry.t_go_s == doctest::Approx(from_truth.telemetry.t_go_s));
  CHECK(from_uncorrected.telemetry.t_go_s != doctest::Approx(from_truth.telemetry.t_go_s));
}
