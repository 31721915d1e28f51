// The air-data bias estimate of section IV.C (air_data_bias.h).
#include "sdr/air_data_bias.h"

#include <cmath>

#include "core/math_constants.h"

namespace chutesim::sdr {
namespace {

constexpr double kBracket_rad = 20.0 * kDegToRad;
constexpr int kSweeps = 3;
constexpr int kHalvings = 60;

// The angle a less b on the circle, in (-pi, pi].
double angleDifference(double a, double b) {
  const double d = std::remainder(a - b, kTwoPi);
  return d;
}

// The zero of f in [lo, hi] by bisection, or `fallback` when f does not change sign there.
template <typename F>
double bisect(F f, double lo, double hi, double fallback) {
  double f_lo = f(lo);
  const double f_hi = f(hi);
  if (!(f_lo * f_hi <= 0.0)) return fallback;
  for (int i = 0; i < kHalvings; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if ((f_mid <= 0.0) == (f_lo <= 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

AirDataBias::AirDataBias(const AirDataBiasParams& p) : m_params(p) {
  const double tau = p.time_constant_s > 0 ? p.time_constant_s : 1.0;
  const double dt = p.period_s > 0 ? p.period_s : 0.025;
  m_gain = 1.0 - std::exp(-dt / tau);
}

void AirDataBias::reset() {
  m_alpha[0] = m_alpha[1] = m_beta[0] = m_beta[1] = 0.0;
  m_time_s = 0.0;
}

void AirDataBias::update(const NavState& nav) {
  const double da = angleDifference(nav.alpha_rad, m_params.hang_alpha_rad);
  const double db = nav.beta_rad - m_params.hang_beta_rad;
  if (m_time_s == 0.0) {
    // The first frame starts both stages at its value (no pull towards zero while they settle).
    m_alpha[0] = m_alpha[1] = da;
    m_beta[0] = m_beta[1] = db;
  } else {
    m_alpha[0] += m_gain * (da - m_alpha[0]);
    m_alpha[1] += m_gain * (m_alpha[0] - m_alpha[1]);
    m_beta[0] += m_gain * (db - m_beta[0]);
    m_beta[1] += m_gain * (m_beta[0] - m_beta[1]);
  }
  m_time_s += m_params.period_s;
}

RotState hangAttitude(const VehicleModel& m, double alpha_guess_rad, double qbar, double v) {
  RotState s{alpha_guess_rad, 0.0, 0.0, 0.0, 0.0};
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    const auto pitch = [&](double a) { return derivative(m, RotState{a, s.beta, 0.0, 0.0, 0.0}, qbar, v).wy; };
    s.alpha = bisect(pitch, alpha_guess_rad - kBracket_rad, alpha_guess_rad + kBracket_rad, s.alpha);
    const auto yaw = [&](double b) { return derivative(m, RotState{s.alpha, b, 0.0, 0.0, 0.0}, qbar, v).wz; };
    s.beta = bisect(yaw, -kBracket_rad, kBracket_rad, s.beta);
  }
  return s;
}

}  // namespace chutesim::sdr
