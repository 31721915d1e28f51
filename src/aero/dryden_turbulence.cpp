// Dryden turbulence, MIL-F-8785C section 3.7.2 (and MIL-HDBK-1797 appendix), as gusts in world ENU.
//
// Shaping filters (MIL-F-8785C table, "Dryden form"), with a = V / L (1/s):
//   longitudinal (here vertical, z): H_u(s) ~ 1 / (1 + s/a)                 R_u(tau) = sigma^2 e^(-a tau)
//   lateral (here x and y):          H_v(s) ~ (1 + sqrt(3) s/a) / (1 + s/a)^2
//                                    R_v(tau) = sigma^2 (1 - a tau / 2) e^(-a tau)
//
// Discretisation: exact for a step over which V is constant (zero-order hold of the airspeed). Each
// filter is written as a linear state-space system driven by white noise; the state advances by its
// transition matrix Phi = e^(A dt) plus a Gaussian increment whose covariance is the exact integral
// Q = int_0^dt e^(A t) B B^T e^(A^T t) dt, so the sequence has the continuous autocorrelation above at
// every sample, for any dt. The states are normalised so that their stationary covariance does not
// depend on a, and the filters start from a draw of that stationary distribution: the gusts have
// their full intensity from t = 0 and keep it when the airspeed changes.
//
// Lateral realisation: z1 = w / (s + a), z2 = a z1 / (s + a) (critically damped pair), output
// y = sigma (sqrt(3) z1 + (1 - sqrt(3)) z2), which is sigma sqrt(a) H_v(s) w up to a constant. With the
// states scaled by sqrt(a) the stationary covariance is P = [[1/2, 1/4], [1/4, 1/4]] and c P c^T = 1.
// With x = a dt: Phi = e^(-x) [[1, 0], [x, 1]] and Q = [[f0, f1], [f1, f2]], f_n = int_0^x u^n e^(-2u) du.
// Stored per lateral axis: the output y (m_gust) and v = sigma z1 (m_state2); in (y, v) the update is
//   y' = e^(-x) (y + (1 - sqrt(3)) x v) + sigma (sqrt(3) w1 + (1 - sqrt(3)) w2),  v' = e^(-x) v + sigma w1.
//
// Random stream: SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014), 53-bit uniforms, Marsaglia's polar method for normals (Marsaglia and Bray, SIAM Review
// 6(3), 1964). Order of draws per step: x (w1, w2), y (w1, w2), z. Bit-identical for the same seed
// wherever std::log, std::exp and std::expm1 round alike (IEEE sqrt is exact everywhere).
#include "aero/dryden_turbulence.h"

#include <algorithm>
#include <cmath>

#include "core/splitmix64.h"

namespace chutesim {
namespace {

constexpr double kSqrt3 = 1.7320508075688772935;

// Turbulence sigma by intensity, m/s. Read roughly off the MIL-HDBK-1797 / MIL-F-8785C medium/high
// altitude chart of turbulence intensity against altitude and probability of exceedance, around
// 10-20 kft: light (1e-2) ~5 ft/s, moderate (1e-3) ~10 ft/s, severe (1e-5) ~20 ft/s.
constexpr double kSigmaLight_mps = 1.5;
constexpr double kSigmaModerate_mps = 3.0;
constexpr double kSigmaSevere_mps = 6.0;

// Above this a dt the filters have forgotten their state (e^-50 ~ 2e-22): clamp so that x e^-x stays
// finite for huge steps or a zero length scale.
constexpr double kMaxStepInScales = 50.0;
// Below this x the f_n are summed as series, avoiding the cancellation in 1 - e^(-2x)(...).
constexpr double kSeriesBelow = 0.5;
constexpr int kSeriesTerms = 25;  // (2x)^k / k! < 1/25! ~ 6e-26 at the last term for 2x < 1

double sigmaFor(const TurbulenceSpec& spec) {
  if (spec.sigma_mps > 0.0) return spec.sigma_mps;
  switch (spec.intensity) {
    case TurbulenceIntensity::kLight: return kSigmaLight_mps;
    case TurbulenceIntensity::kModerate: return kSigmaModerate_mps;
    case TurbulenceIntensity::kSevere: return kSigmaSevere_mps;
    case TurbulenceIntensity::kNone: break;
  }
  return 0.0;
}

// f_n(x) = int_0^x u^n e^(-2u) du for n = 1, 2; f_0 uses expm1 directly.
double momentIntegral(int n, double x) {
  if (x < kSeriesBelow) {
    // e^(-2u) = sum_k (-2u)^k / k!, integrated term by term: sum_k (-2)^k x^(n+k+1) / (k! (n+k+1)).
    double sum = 0.0;
    double term = std::pow(x, n + 1);  // (-2x)^k / k! * x^(n+1), k = 0
    for (int k = 0; k < kSeriesTerms; ++k) {
      sum += term / static_cast<double>(n + k + 1);
      term *= -2.0 * x / static_cast<double>(k + 1);
    }
    return sum;
  }
  const double e = std::exp(-2.0 * x);
  if (n == 1) return (1.0 - e * (1.0 + 2.0 * x)) / 4.0;
  return (1.0 - e * (1.0 + 2.0 * x + 2.0 * x * x)) / 4.0;
}

}  // namespace

DrydenTurbulence::DrydenTurbulence(const TurbulenceSpec& spec, std::uint64_t seed)
    : m_sigma(sigmaFor(spec)), m_length(spec.length_scale_m), m_rng(seed) {
  if (m_sigma <= 0.0) return;  // calm: the stream is never touched
  // Start on the stationary distribution: lateral (z1, z2) ~ N(0, [[1/2, 1/4], [1/4, 1/4]]) by its
  // Cholesky factor [[1/sqrt2, 0], [sqrt2/4, 1/(2 sqrt2)]]; vertical ~ N(0, 1).
  const double invSqrt2 = 1.0 / std::sqrt(2.0);
  for (int axis = 0; axis < 2; ++axis) {
    const double n1 = normal();
    const double n2 = normal();
    const double z1 = invSqrt2 * n1;
    const double z2 = 0.5 * invSqrt2 * (n1 + n2);
    m_gust[axis] = m_sigma * (kSqrt3 * z1 + (1.0 - kSqrt3) * z2);
    m_state2[axis] = m_sigma * z1;
  }
  m_gust[2] = m_sigma * normal();
}

Vec3 DrydenTurbulence::step(double dt_s, double airspeed_mps) {
  if (m_sigma <= 0.0) return m_gust;  // zero, and no draws
  // Step length in correlation times, x = dt V / L (frozen-field hypothesis, MIL-F-8785C 3.7).
  double x = kMaxStepInScales;
  if (m_length > 0.0) x = std::min(dt_s * std::max(airspeed_mps, 0.0) / m_length, kMaxStepInScales);
  if (!(x > 0.0)) return m_gust;  // no distance flown through the frozen field: gusts unchanged

  const double decay = std::exp(-x);

  // Lateral: exact increment covariance Q = [[f0, f1], [f1, f2]] and its Cholesky factor.
  const double f0 = -0.5 * std::expm1(-2.0 * x);
  const double f1 = momentIntegral(1, x);
  const double f2 = momentIntegral(2, x);
  const double l11 = std::sqrt(f0);
  const double l21 = f1 / l11;
  const double l22 = std::sqrt(std::max((f0 * f2 - f1 * f1) / f0, 0.0));
  for (int axis = 0; axis < 2; ++axis) {
    const double n1 = normal();
    const double n2 = normal();
    const double w1 = l11 * n1;
    const double w2 = l21 * n1 + l22 * n2;
    const double y = m_gust[axis];
    const double v = m_state2[axis];
    m_gust[axis] = decay * (y + (1.0 - kSqrt3) * x * v) + m_sigma * (kSqrt3 * w1 + (1.0 - kSqrt3) * w2);
    m_state2[axis] = decay * v + m_sigma * w1;
  }

  // Vertical: first-order Gauss-Markov, exact: u' = e^-x u + sigma sqrt(1 - e^-2x) n.
  m_gust[2] = decay * m_gust[2] + m_sigma * std::sqrt(-std::expm1(-2.0 * x)) * normal();
  return m_gust;
}

double DrydenTurbulence::normal() {
  if (m_has_spare) {
    m_has_spare = false;
    return m_spare;
  }
  // Marsaglia polar method: a uniform point in the unit disc gives two independent normals.
  // Rejection loop: accepts with probability pi/4 per try.
  constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;  // 2^-53
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * static_cast<double>(splitMix64Next(m_rng) >> 11) * kTwoPow53Inv - 1.0;
    v = 2.0 * static_cast<double>(splitMix64Next(m_rng) >> 11) * kTwoPow53Inv - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  m_spare = v * factor;
  m_has_spare = true;
  return u * factor;
}

}  // namespace chutesim
