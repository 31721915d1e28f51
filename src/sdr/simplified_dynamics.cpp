// The simplified rotational dynamics of paper section II.C (eq. 1, 5, 6, 7, with eq. 9 for the
// freestream in body axes). Flight-software rules: no allocation, no exceptions, no I/O, and every
// loop bounded (the only loop is the table search, at most log2(kMaxTablePoints) + 1 passes).
#include "chutesim/sdr/simplified_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chutesim/math_constants.h"

namespace chutesim::sdr {
namespace {

// The kinematics of eq. 5 divide by cos(beta) through tan(beta): the Euler sequence of eq. 2 is
// singular at beta = +-90 deg. The dynamics evaluate every function of beta at beta clamped to
// +-(pi/2 - kBetaMargin_rad), so tan(beta) = sin(beta) / cos(beta) stays below about 1e6 and
// finite; the state itself is not changed. 1e-6 rad is far below any navigated or physical
// sideslip resolution, so the clamp never acts in the motions of interest (|beta| of a few
// degrees under the drogues).
constexpr double kBetaMargin_rad = 1e-6;

// Below this speed of the attach point through the air the direction of eq. 1 is undefined; the
// chute force is then taken as zero (only reachable with V ~ 0, which navStateValid lets through
// at the bound V = 0 of its range).
constexpr double kMinAttachSpeed_mps = 1e-9;

// Wraps x into [x0, x0 + 2 pi).
double wrapInto(double x, double x0) {
  double d = x - x0;
  // The common case, already inside one period, needs no division (this runs four times per RK4 step).
  if (d >= 0 && d < kTwoPi) return x;
  d = std::fmod(d, kTwoPi);
  if (d < 0) d += kTwoPi;
  // fmod of a tiny negative number can round to exactly 2 pi after the addition.
  if (d >= kTwoPi) d = 0;
  return x0 + d;
}

double lerp(double x0, double y0, double x1, double y1, double x) {
  const double dx = x1 - x0;
  if (!(dx > 0)) return y0;
  return y0 + (y1 - y0) * (x - x0) / dx;
}

void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// s + h k, for the intermediate RK4 stages.
RotState axpy(const RotState& s, double h, const RotState& k) {
  return RotState{s.alpha + h * k.alpha, s.beta + h * k.beta, s.wx + h * k.wx, s.wy + h * k.wy,
                  s.wz + h * k.wz};
}

}  // namespace

double StaticTable::eval(double x_rad) const {
  if (n <= 0) return 0.0;
  if (n == 1) return y[0];
  const int last = std::min(n, kMaxTablePoints) - 1;
  const double* xb = x.data();
  // A NaN query (or an infinite one on a periodic table) has no value: NaN out, without raising
  // the invalid flag (isfinite does not compare).
  if (std::isnan(x_rad) || (periodic && !std::isfinite(x_rad))) return std::numeric_limits<double>::quiet_NaN();
  double xq = x_rad;
  if (periodic) {
    xq = wrapInto(x_rad, xb[0]);
    // Past the last node the table closes on its first node one period later.
    if (xq >= xb[last]) return lerp(xb[last], y[last], xb[0] + kTwoPi, y[0], xq);
  } else {
    if (xq <= xb[0]) return y[0];  // clamped at both ends
    if (xq >= xb[last]) return y[last];
  }
  int i = 0;
  if (uniform_dx > 0) {
    // Evenly spaced: the interval index directly (clamped against round-off at the ends).
    i = std::clamp(static_cast<int>((xq - xb[0]) / uniform_dx), 0, last - 1);
  } else {
    // Binary search (bounded: O(log n)) for the interval [x[i], x[i+1]) holding xq.
    const double* hi = std::upper_bound(xb, xb + last + 1, xq);
    i = std::clamp(static_cast<int>(hi - xb) - 1, 0, last - 1);
  }
  return lerp(xb[i], y[i], xb[i + 1], y[i + 1], xq);
}

void StaticTable::finalize() {
  uniform_dx = 0;
  const int count = std::min(n, kMaxTablePoints);
  if (count < 2) return;
  const double dx = (x[static_cast<size_t>(count - 1)] - x[0]) / (count - 1);
  if (!(dx > 0)) return;
  for (int i = 1; i < count; ++i) {
    // Spacing uniform to 1e-9 of a step: then the index formula lands in the right interval.
    if (std::abs(x[static_cast<size_t>(i)] - (x[0] + i * dx)) > 1e-9 * dx) return;
  }
  uniform_dx = dx;
}

RotState derivative(const VehicleModel& m, const RotState& s, double qbar_Pa, double vinf_mps) {
  const double beta = std::clamp(s.beta, -0.5 * kPi + kBetaMargin_rad, 0.5 * kPi - kBetaMargin_rad);
  const double ca = std::cos(s.alpha), sa = std::sin(s.alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double w[3] = {s.wx, s.wy, s.wz};
  const double* r = m.attach_m;

  // eq. 9: the freestream in body axes; eq. 1: the chute force opposes the attach point's air velocity.
  // Without a chute (the free flight after release) there is no force to compute.
  double f[3] = {0.0, 0.0, 0.0};
  if (m.chute_drag_area_m2 != 0.0) {
    double w_x_r[3];
    cross(w, r, w_x_r);
    const double u[3] = {vinf_mps * cb * ca + w_x_r[0], vinf_mps * sb + w_x_r[1], vinf_mps * cb * sa + w_x_r[2]};
    const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (speed > kMinAttachSpeed_mps) {
      const double scale = -qbar_Pa * m.chute_drag_area_m2 / speed;
      f[0] = scale * u[0];
      f[1] = scale * u[1];
      f[2] = scale * u[2];
    }
  }

  // eq. 7: static aerodynamic moments about the CG plus the chute moment R x F.
  double r_x_f[3];
  cross(r, f, r_x_f);
  const double qsc = qbar_Pa * m.reference_area_m2 * m.reference_length_m;
  const double mx = r_x_f[0];
  double my = qsc * m.cm_alpha.eval(s.alpha) + r_x_f[1];
  double mz = qsc * m.cn_beta.eval(s.beta) + r_x_f[2];
  if (m.cmq_alpha_total.n > 0 && vinf_mps > kMinAttachSpeed_mps) {
    // Dynamic damping, as the truth model's tables give it (capsule_aero.cpp): cos(alpha_total) =
    // cos(alpha) cos(beta) for the freestream of eq. 9.
    const double alpha_total = std::acos(std::clamp(ca * cb, -1.0, 1.0));
    const double damping = qsc * m.reference_length_m / (2.0 * vinf_mps) * m.cmq_alpha_total.eval(alpha_total);
    my += damping * s.wy;
    mz += damping * s.wz;
  }

  RotState d;
  // eq. 5: kinematics of the Euler sequence of eq. 2.
  // tan(beta) from the sine and cosine already taken (no third transcendental per evaluation).
  d.alpha = s.wy - (s.wx * ca + s.wz * sa) * (sb / cb);
  d.beta = s.wx * sa - s.wz * ca;
  // eq. 6: Euler's equations with the principal inertias.
  d.wx = (mx + s.wy * s.wz * (m.iyy_kgm2 - m.izz_kgm2)) / m.ixx_kgm2;
  d.wy = (my + s.wx * s.wz * (m.izz_kgm2 - m.ixx_kgm2)) / m.iyy_kgm2;
  d.wz = (mz + s.wx * s.wy * (m.ixx_kgm2 - m.iyy_kgm2)) / m.izz_kgm2;
  return d;
}

RotState rk4Step(const VehicleModel& m, const RotState& s, double qbar_Pa, double vinf_mps, double h) {
  return rk4StepFrom(m, s, derivative(m, s, qbar_Pa, vinf_mps), qbar_Pa, vinf_mps, h);
}

RotState rk4StepFrom(const VehicleModel& m, const RotState& s, const RotState& k1, double qbar_Pa, double vinf_mps,
                     double h) {
  // Classical fourth-order Runge-Kutta.
  const RotState k2 = derivative(m, axpy(s, 0.5 * h, k1), qbar_Pa, vinf_mps);
  const RotState k3 = derivative(m, axpy(s, 0.5 * h, k2), qbar_Pa, vinf_mps);
  const RotState k4 = derivative(m, axpy(s, h, k3), qbar_Pa, vinf_mps);
  const double h6 = h / 6.0;
  RotState out{s.alpha + h6 * (k1.alpha + 2.0 * k2.alpha + 2.0 * k3.alpha + k4.alpha),
               s.beta + h6 * (k1.beta + 2.0 * k2.beta + 2.0 * k3.beta + k4.beta),
               s.wx + h6 * (k1.wx + 2.0 * k2.wx + 2.0 * k3.wx + k4.wx),
               s.wy + h6 * (k1.wy + 2.0 * k2.wy + 2.0 * k3.wy + k4.wy),
               s.wz + h6 * (k1.wz + 2.0 * k2.wz + 2.0 * k3.wz + k4.wz)};
  // alpha lives in [0, 2 pi) (nav_state.h convention).
  out.alpha = wrapInto(out.alpha, 0.0);
  return out;
}

}  // namespace chutesim::sdr
