// The free-flight score of a candidate release (free_flight_score.h).
#include "sdr/free_flight_score.h"

#include <algorithm>
#include <cmath>

#include "chutesim/math_constants.h"
#include "sdr/integration_steps.h"

namespace chutesim::sdr {
namespace {

// Below this sin(alpha_total) the total angle's rate is undefined (alpha_total at 0 or 180 deg);
// it is then taken as zero, and no minimum is sought between the steps on either side.
constexpr double kMinSinAlphaTotal = 1e-9;

// The total angle of attack (deg) and its rate (deg/s) at state `s` with derivative `d`:
// d/dt acos(c) = -c' / sin(alpha_total), c = cos(alpha) cos(beta).
struct AlphaTotal {
  double deg = 0;
  double rate_dps = 0;
};
AlphaTotal alphaTotal(const RotState& s, const RotState& d) {
  const double ca = std::cos(s.alpha), sa = std::sin(s.alpha);
  const double cb = std::cos(s.beta), sb = std::sin(s.beta);
  const double c = std::clamp(ca * cb, -1.0, 1.0);
  const double sin_total = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double c_rate = -(sa * cb * d.alpha + ca * sb * d.beta);
  AlphaTotal out;
  out.deg = std::acos(c) * kRadToDeg;
  out.rate_dps = sin_total > kMinSinAlphaTotal ? -c_rate / sin_total * kRadToDeg : 0.0;
  return out;
}

// The smallest value of the cubic Hermite interpolant through (a0, rate0) and (a1, rate1) a step h
// apart, where it has an interior minimum (falling at the start, rising at the end); otherwise the
// smaller end value. p(theta) = c0 + c1 theta + c2 theta^2 + c3 theta^3, theta in [0, 1].
double stepMinimum(const AlphaTotal& a, const AlphaTotal& b, double h) {
  const double ends = std::min(a.deg, b.deg);
  if (!(a.rate_dps < 0.0 && b.rate_dps > 0.0)) return ends;
  const double c1 = h * a.rate_dps;
  const double c2 = 3.0 * (b.deg - a.deg) - 2.0 * h * a.rate_dps - h * b.rate_dps;
  const double c3 = 2.0 * (a.deg - b.deg) + h * a.rate_dps + h * b.rate_dps;
  // p'(theta) = c1 + 2 c2 theta + 3 c3 theta^2 is negative at 0 and positive at 1: one root
  // between. Its stable form (no cancellation): q = -(c2 + sign(c2) sqrt(disc)), roots q / (3 c3)
  // and c1 / q; the discriminant is positive since p' changes sign.
  const double disc = std::max(0.0, c2 * c2 - 3.0 * c3 * c1);
  const double q = -(c2 + std::copysign(std::sqrt(disc), c2));
  double theta = 0.5;
  if (q != 0.0) {
    const double r1 = c1 / q;
    const double r2 = c3 != 0.0 ? q / (3.0 * c3) : -1.0;
    theta = r1 >= 0.0 && r1 <= 1.0 ? r1 : r2;
  }
  theta = std::clamp(theta, 0.0, 1.0);
  const double p = a.deg + theta * (c1 + theta * (c2 + theta * c3));
  // A total angle is never negative (the interpolant can dip past 0 only at the apex-forward kink).
  return std::clamp(p, 0.0, ends);
}

}  // namespace

double alphaTotalDeg(const RotState& s) {
  return std::acos(std::clamp(std::cos(s.alpha) * std::cos(s.beta), -1.0, 1.0)) * kRadToDeg;
}

double freeFlightMinAlphaTotalDeg(const VehicleModel& m, const RotState& s0, double qbar, double v, double horizon_s,
                                  double max_step_s, int* steps, double give_up_at_deg) {
  // Equal steps of at most max_step_s that end exactly at the horizon.
  const int n = stepsCovering(horizon_s, max_step_s);
  const double h = n > 0 ? horizon_s / n : 0.0;
  RotState s = s0;
  RotState k1 = derivative(m, s, qbar, v);
  AlphaTotal previous = alphaTotal(s, k1);
  double lowest = previous.deg;
  int taken = 0;
  while (taken < n && lowest > give_up_at_deg) {
    s = rk4StepFrom(m, s, k1, qbar, v, h);
    ++taken;
    k1 = derivative(m, s, qbar, v);
    const AlphaTotal now = alphaTotal(s, k1);
    lowest = std::min(lowest, stepMinimum(previous, now, h));
    previous = now;
  }
  if (steps != nullptr) *steps += taken;
  return lowest;
}

}  // namespace chutesim::sdr
