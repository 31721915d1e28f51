#pragma once
// Section IV.C's suggestion, which the paper did not try: wind-unaware navigation derives alpha and
// beta from the inertial velocity, so a steady wind biases both by about its speed over V (a few
// degrees). Under the drogues the capsule swings about its hang attitude, so the mean of the
// navigated angles over the ride, less the hang attitude of the flight software's own model,
// estimates the bias; the robust strategy subtracts it before it predicts. The mean is a
// two-stage exponential average (its ripple from a swing of angular frequency w is the swing's
// amplitude over (w tau)^2: 0.05 deg for 10 deg at w = 2.8 rad/s and tau = 5 s). Flight-software
// rules: no allocation, no exceptions, O(1) per frame.
#include "sdr/nav_state.h"
#include "sdr/simplified_dynamics.h"

namespace chutesim::sdr {

struct AirDataBiasParams {
  double hang_alpha_rad = 0;       // the model's hang attitude under the drogues (hangAttitude())
  double hang_beta_rad = 0;
  double time_constant_s = 5.0;    // of each of the two averaging stages
  double settle_s = 15.0;          // averaged this long before the estimate is used (3 time constants)
  double period_s = 0.025;         // frame period
};

class AirDataBias {
 public:
  explicit AirDataBias(const AirDataBiasParams& p);
  void reset();
  // One valid navigated frame (screened by the caller).
  void update(const NavState& nav);
  bool known() const { return m_time_s >= m_params.settle_s; }
  double alphaBias() const { return known() ? m_alpha[1] : 0.0; }  // rad: navigated minus hang
  double betaBias() const { return known() ? m_beta[1] : 0.0; }

 private:
  AirDataBiasParams m_params;
  double m_gain = 0;            // 1 - exp(-period / tau)
  double m_alpha[2] = {0, 0};   // the two stages, of the navigated angle less the hang angle
  double m_beta[2] = {0, 0};
  double m_time_s = 0;          // averaged so far
};

// The hang attitude of the simplified model under the drogues (eq. 7 with no rates: the static
// moments and the chute's balance), near `alpha_guess_rad` and zero sideslip: pitch and yaw
// solved in turn by bisection within 20 deg of the guess. The guess is returned where no balance
// lies there. Bounded: 3 sweeps of 60 halvings each.
RotState hangAttitude(const VehicleModel& m, double alpha_guess_rad, double qbar_Pa, double vinf_mps);

}  // namespace chutesim::sdr
