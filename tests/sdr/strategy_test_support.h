#pragma once
// Shared helpers for the strategy tests: a valid navigated state and a frame clock at 40 Hz.
#include <cmath>

#include "chutesim/sdr/nav_state.h"

namespace chutesim::sdr::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt40Hz = 0.025;                  // the paper's 40 Hz execution rate
constexpr double kAlphaHang = 147.0 * kPi / 180.0;  // paper II.D, representative EM-2 hang angle

// A valid state hanging under the drogues with the given pitch and yaw rates; window closed.
inline NavState hangingState(double q_radps, double r_radps) {
  NavState n;
  n.t_s = 0.0;
  n.altitude_m = 2400.0;
  n.alpha_rad = kAlphaHang;
  n.beta_rad = 0.0;
  n.p_radps = 0.0;
  n.q_radps = q_radps;
  n.r_radps = r_radps;
  n.qbar_Pa = 2500.0;
  n.vinf_mps = 65.0;
  return n;
}

// The window open from t_open_s to t_close_s (closed interval: the executive reports it open at
// t_close_s, with zero time left, so a frame-aligned close still has its forced frame).
inline void setWindow(NavState& n, double t_s, double t_open_s, double t_close_s) {
  n.t_s = t_s;
  n.window.open = t_s >= t_open_s && t_s <= t_close_s;
  n.window.time_since_open_s = n.window.open ? t_s - t_open_s : 0.0;
  n.window.time_to_close_s = n.window.open ? t_close_s - t_s : 0.0;
}

// A pure pitch oscillation under the drogue, alpha - alpha_hang = -(A/w) cos(w t), so that
// alpha-dot = q = A sin(w t) (paper eq. 5 with beta = 0; eq. 25 for the restoring oscillation).
inline NavState pitchOscillation(double t_s, double amp_radps, double omega_radps, double t_open_s,
                                 double t_close_s) {
  NavState n = hangingState(amp_radps * std::sin(omega_radps * t_s), 0.0);
  n.alpha_rad = kAlphaHang - amp_radps / omega_radps * std::cos(omega_radps * t_s);
  setWindow(n, t_s, t_open_s, t_close_s);
  return n;
}

}  // namespace chutesim::sdr::test
