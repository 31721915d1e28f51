// The ride march with cubic Hermite dense output (ride_march.h).
#include "sdr/ride_march.h"

#include <algorithm>
#include <cmath>

#include "chutesim/math_constants.h"

namespace chutesim::sdr {
namespace {

// A time within this fraction of a step of a node is the node (the rounding of a sum of steps).
constexpr double kAtNode = 1e-9;

// Cubic Hermite interpolation between (y0, f0) and (y1, f1) a step h apart, at theta in [0, 1].
double hermite(double y0, double f0, double y1, double f1, double h, double theta) {
  const double t2 = theta * theta, t3 = t2 * theta;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + theta) * h * f0 + (3.0 * t2 - 2.0 * t3) * y1 +
         (t3 - t2) * h * f1;
}

}  // namespace

RideMarch::RideMarch(const VehicleModel& m, const RotState& start, double qbar_Pa, double vinf_mps, double step_s,
                     int* steps, int max_nodes)
    : m_model(m),
      m_qbar(qbar_Pa),
      m_v(vinf_mps),
      m_h(step_s),
      m_steps(steps),
      m_max_nodes(std::max(max_nodes, 0)) {
  m_a.y = start;
  m_a.f = derivative(m, start, qbar_Pa, vinf_mps);
  m_b = m_a;
}

void RideMarch::advance() {
  m_a = m_b;
  m_b.y = rk4StepFrom(m_model, m_a.y, m_a.f, m_qbar, m_v, m_h);
  m_b.f = derivative(m_model, m_b.y, m_qbar, m_v);
  m_b.t = m_a.t + m_h;
  ++*m_steps;
}

RotState RideMarch::at(double t_s) {
  if (!(m_h > 0)) return m_a.y;
  // Take nodes until t_s lies in [a, b] (a = b = the start until the first node is taken).
  while (t_s > m_b.t + kAtNode * m_h && m_nodes < m_max_nodes) {
    advance();
    ++m_nodes;
  }
  if (t_s <= m_a.t + kAtNode * m_h) return m_a.y;
  if (t_s >= m_b.t - kAtNode * m_h) return m_b.y;
  const double theta = (t_s - m_a.t) / m_h;
  // alpha is wrapped into [0, 2 pi) at each node: interpolate b's alpha on a's side of the wrap.
  double alpha_b = m_b.y.alpha;
  if (alpha_b - m_a.y.alpha > kPi) alpha_b -= kTwoPi;
  if (m_a.y.alpha - alpha_b > kPi) alpha_b += kTwoPi;
  RotState s;
  s.alpha = hermite(m_a.y.alpha, m_a.f.alpha, alpha_b, m_b.f.alpha, m_h, theta);
  s.beta = hermite(m_a.y.beta, m_a.f.beta, m_b.y.beta, m_b.f.beta, m_h, theta);
  s.wx = hermite(m_a.y.wx, m_a.f.wx, m_b.y.wx, m_b.f.wx, m_h, theta);
  s.wy = hermite(m_a.y.wy, m_a.f.wy, m_b.y.wy, m_b.f.wy, m_h, theta);
  s.wz = hermite(m_a.y.wz, m_a.f.wz, m_b.y.wz, m_b.f.wz, m_h, theta);
  if (s.alpha < 0) s.alpha += kTwoPi;
  if (s.alpha >= kTwoPi) s.alpha -= kTwoPi;
  return s;
}

}  // namespace chutesim::sdr
