#include "aero/capsule_aero.h"

#include "core/number_format.h"

#include <cmath>

#include "core/air_angles.h"
#include "core/input_error.h"

namespace chutesim {

namespace {

// Value indices of the three tables, in the order their columns are requested in load().
constexpr int kCA = 0, kCN = 1, kCmMrp = 2;  // static_alpha.csv
constexpr int kCY = 0, kCnMrp = 1;           // static_beta.csv
constexpr int kCmq = 0;                      // damping.csv

constexpr double kAlphaPeriodDeg = 360.0;
// Relative tolerance for "the 360 deg row repeats the 0 deg row": the generator writes 12 significant
// digits, and an identical row is what it writes, so anything above print round-off is a wrong table.
constexpr double kPeriodicRowTolerance = 1e-9;

// Checks that a table's first axis lies inside [lo, hi] (degrees), naming the file and column.
void checkAxisRange(const GridTable& t, const std::string& column, double lo, double hi) {
  const std::vector<double>& a = t.axis(0);
  if (a.front() < lo || a.back() > hi) {
    throw InputError(SourceLoc{t.name(), 0, column}, "axis '" + column + "' spans [" +
                                                         formatNumber(a.front()) + ", " +
                                                         formatNumber(a.back()) + "] deg, outside [" +
                                                         formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
}

// A table that spans a full period must repeat its first row as its last (alpha 0 and 360 deg are the
// same attitude); otherwise the wrap would hide a discontinuity.
void checkPeriodicRows(const GridTable& t, const std::vector<std::string>& values) {
  const std::vector<double>& a = t.axis(0);
  if (a.back() - a.front() > kAlphaPeriodDeg) {
    throw InputError(SourceLoc{t.name(), 0, "alpha_deg"},
                     "axis 'alpha_deg' spans more than one period (360 deg)");
  }
  if (a.back() - a.front() < kAlphaPeriodDeg) return;  // the wrap closes the gap itself
  for (double mach : t.axis(1)) {
    for (size_t k = 0; k < values.size(); ++k) {
      const double first = t.eval(static_cast<int>(k), a.front(), mach);
      const double last = t.eval(static_cast<int>(k), a.back(), mach);
      if (std::abs(first - last) > kPeriodicRowTolerance * (1.0 + std::abs(first))) {
        throw InputError(SourceLoc{t.name(), 0, values[k]},
                         "periodic table: " + values[k] + " at alpha_deg = " + formatNumber(a.back()) +
                             " must repeat its value at alpha_deg = " + formatNumber(a.front()) + " (mach " +
                             formatNumber(mach) + ": " + formatNumber(last) + " vs " + formatNumber(first) +
                             ")");
      }
    }
  }
}

// Absolute tolerance on a coefficient for the loader's symmetry checks, scaled by (1 + |value|): the
// generator writes mirrored values as exact negations, and 12 significant digits, so a table that is
// symmetric by construction passes with margin while a hand-edited, non-axisymmetric one does not.
constexpr double kSymmetryTolerance = 1e-9;

bool differs(double a, double b) { return std::abs(a - b) > kSymmetryTolerance * (1.0 + std::abs(b)); }

// The pitch-plane cut of an axisymmetric body: CA(360 - a) = CA(a), CN and Cm antisymmetric about 180 deg
// (alpha and 360 - alpha are the same total angle of attack seen from phi = 0 and phi = 180 deg).
void checkAlphaSymmetry(const GridTable& t, const std::vector<std::string>& values) {
  const double signs[3] = {1.0, -1.0, -1.0};  // CA, CN, Cm
  for (double alpha : t.axis(0)) {
    for (double mach : t.axis(1)) {
      for (int k = 0; k < 3; ++k) {
        const double v = t.eval(k, alpha, mach);
        const double mirrored = signs[k] * t.eval(k, kAlphaPeriodDeg - alpha, mach);
        if (differs(v, mirrored)) {
          throw InputError(SourceLoc{t.name(), 0, values[static_cast<size_t>(k)]},
                           "axisymmetric model: " + values[static_cast<size_t>(k)] + " must be " +
                               (k == 0 ? "symmetric" : "antisymmetric") + " about alpha_deg = 180 (alpha " +
                               formatNumber(alpha) + ", mach " + formatNumber(mach) + ": " + formatNumber(v) +
                               " vs " + formatNumber(mirrored) + ")");
        }
      }
    }
  }
}

// Plane symmetry only: CN and Cm vanish at alpha 0 and 180 deg, the poles of the total angle of attack,
// where the aerodynamic roll is undefined and a normal force would have no direction to take.
void checkPoles(const GridTable& t, const std::vector<std::string>& values) {
  for (double alpha : {0.0, 180.0}) {
    for (double mach : t.axis(1)) {
      for (int k = 1; k < 3; ++k) {  // CN, Cm
        const double v = t.eval(k, alpha, mach);
        if (std::abs(v) > 1e-12) {
          throw InputError(SourceLoc{t.name(), 0, values[static_cast<size_t>(k)]},
                           "plane-symmetric model: " + values[static_cast<size_t>(k)] + " must be 0 at alpha_deg = " +
                               formatNumber(alpha) + " (mach " + formatNumber(mach) + ": " + formatNumber(v) + ")");
        }
      }
    }
  }
}

// The yaw-plane cut: CY and Cn odd in beta (phi = +90 and -90 deg see the same in-plane flow), spanning
// exactly [-90, 90] deg (aT from 90 to 180 deg), and at beta = 90 deg (velocity along +y) equal to the
// alpha = 90 deg row turned by 90 deg about x (velocity along +z): CY = -CN, Cn = -Cm. The last makes the
// blend continuous at aT = 90 deg, below which only the alpha table is used.
void checkBetaCut(const GridTable& beta, const GridTable& alpha, bool plane_symmetric) {
  const std::vector<double>& b = beta.axis(0);
  if (b.front() != -90.0 || b.back() != 90.0) {
    throw InputError(SourceLoc{beta.name(), 0, "beta_deg"},
                     "axis 'beta_deg' must span exactly [-90, 90] deg (the yaw cut covers total AoA 90..180), "
                     "found [" + formatNumber(b.front()) + ", " + formatNumber(b.back()) + "]");
  }
  const char* names[2] = {"CY", "Cn"};
  for (double beta_deg : b) {
    for (double mach : beta.axis(1)) {
      for (int k = 0; k < 2; ++k) {
        const double v = beta.eval(k, beta_deg, mach);
        const double mirrored = -beta.eval(k, -beta_deg, mach);
        if (differs(v, mirrored)) {
          throw InputError(SourceLoc{beta.name(), 0, names[k]},
                           std::string("axisymmetric model: ") + names[k] + " must be odd in beta (beta " +
                               formatNumber(beta_deg) + ", mach " + formatNumber(mach) + ": " +
                               formatNumber(v) + " vs " + formatNumber(mirrored) + ")");
        }
      }
    }
  }
  for (double mach : beta.axis(1)) {
    // In-plane at aT = 90 deg, phi = +-90 deg: the alpha = 90 row, or with plane symmetry the mean of
    // the alpha = 90 and 270 deg rows (the two halves in-plane).
    const auto in_plane = [&](int k) {
      const double near = alpha.eval(k, 90.0, mach);
      return plane_symmetric ? 0.5 * (near - alpha.eval(k, 270.0, mach)) : near;
    };
    const double pairs[2][2] = {{beta.eval(kCY, 90.0, mach), -in_plane(kCN)}, {beta.eval(kCnMrp, 90.0, mach), -in_plane(kCmMrp)}};
    for (int k = 0; k < 2; ++k) {
      if (differs(pairs[k][0], pairs[k][1])) {
        throw InputError(SourceLoc{beta.name(), 0, names[k]},
                         std::string(plane_symmetric ? "plane-symmetric" : "axisymmetric") + " model: " + names[k] +
                             " at beta_deg = 90 must equal " + (k == 0 ? "-CN" : "-Cm") + " of " + alpha.name() +
                             (plane_symmetric ? " at alpha_deg = 90 less that at 270, halved" : " at alpha_deg = 90") +
                             " (mach " + formatNumber(mach) + ": " + formatNumber(pairs[k][0]) + " vs " +
                             formatNumber(pairs[k][1]) + ")");
      }
    }
  }
}

}  // namespace

namespace {
// The checks of a spec that do not need its tables.
void checkSpec(const CapsuleAeroSpec& spec) {
  if (!(spec.reference_area_m2 > 0.0) || !std::isfinite(spec.reference_area_m2)) {
    throw InputError(spec.loc, "reference area must be positive and finite");
  }
  if (!(spec.reference_length_m > 0.0) || !std::isfinite(spec.reference_length_m)) {
    throw InputError(spec.loc, "reference length must be positive and finite");
  }
  if (!std::isfinite(spec.cmq_factor) || !spec.cg_m.allFinite() || !spec.moment_reference_m.allFinite()) {
    throw InputError(spec.loc, "cmq factor, CG and moment reference point must be finite");
  }
  for (const double factor : {spec.ca_factor, spec.cn_factor, spec.cm_factor, spec.cy_factor, spec.cn_beta_factor}) {
    if (!std::isfinite(factor)) throw InputError(spec.loc, "aero coefficient factors must be finite");
  }
}
}  // namespace

CapsuleAero CapsuleAero::load(const CapsuleAeroSpec& spec) {
  checkSpec(spec);
  CapsuleAero aero;
  aero.m_spec = spec;
  const std::vector<std::string> alpha_values = {"CA", "CN", "Cm"};
  aero.m_alpha = GridTable::load(spec.static_alpha_table, {"alpha_deg", "mach"}, alpha_values);
  aero.m_beta = GridTable::load(spec.static_beta_table, {"beta_deg", "mach"}, {"CY", "Cn"});
  // The damping table may depend on Mach (issue 18): its header says so with a mach column.
  aero.m_damping = GridTable::load(spec.damping_table, {"alpha_total_deg"}, {"Cmq"}, "mach");

  checkPeriodicRows(aero.m_alpha, alpha_values);
  aero.m_alpha.setPeriodic(kAlphaPeriodDeg);
  if (spec.plane_symmetric) {
    checkPoles(aero.m_alpha, alpha_values);
  } else {
    checkAlphaSymmetry(aero.m_alpha, alpha_values);
  }
  // beta of eq. 9 is an asin, alpha_total of eq. 32 an acos: a table outside their ranges is a mistake.
  checkAxisRange(aero.m_beta, "beta_deg", -90.0, 90.0);
  checkBetaCut(aero.m_beta, aero.m_alpha, spec.plane_symmetric);
  checkAxisRange(aero.m_damping, "alpha_total_deg", 0.0, 180.0);
  return aero;
}

CapsuleAero CapsuleAero::withSpec(const CapsuleAeroSpec& spec) const {
  if (spec.static_alpha_table != m_spec.static_alpha_table || spec.static_beta_table != m_spec.static_beta_table ||
      spec.damping_table != m_spec.damping_table) {
    return load(spec);
  }
  checkSpec(spec);
  CapsuleAero aero = *this;
  aero.m_spec = spec;
  return aero;
}

void CapsuleAero::staticCoefficients(const Vec3& v_hat, double mach, Vec3* force_coef,
                                     Vec3* moment_mrp_coef) const {
  // Total angle of attack (eq. 32) and aerodynamic roll phi from the direction itself: atan2 keeps aT
  // accurate near 0 and 180 deg; cos phi, sin phi come without trigonometry. At aT = 0 or 180 deg phi is
  // undefined and CN = Cm = 0 there, so phi = 0.
  const double rho = std::sqrt(v_hat.y() * v_hat.y() + v_hat.z() * v_hat.z());
  const double at_deg = std::atan2(rho, v_hat.x()) * kRadToDeg;
  const double cos_phi = rho > 0.0 ? v_hat.z() / rho : 1.0;
  const double sin_phi = rho > 0.0 ? v_hat.y() / rho : 0.0;

  // Pitch cut: phi = 0 is alpha = aT; phi = 180 deg is alpha = 360 - aT, where n_hat = -z and m_hat = -y,
  // so the table's CN and Cm change sign to become in-plane values.
  const bool near_half = cos_phi >= 0.0;
  const double alpha_deg = near_half ? at_deg : kAlphaPeriodDeg - at_deg;
  const double sign_p = near_half ? 1.0 : -1.0;
  // The dispersion factors of the spec scale the table values here, before any CG transfer.
  double ca = m_spec.ca_factor * m_alpha.eval(kCA, alpha_deg, mach);
  const double cn_pitch = sign_p * (m_spec.cn_factor * m_alpha.eval(kCN, alpha_deg, mach));
  const double cm_pitch = sign_p * (m_spec.cm_factor * m_alpha.eval(kCmMrp, alpha_deg, mach));
  // Plane symmetry only: both halves, shared by h = (1 + cos phi) / 2 (header).
  double cn_standin = cn_pitch, cm_standin = cm_pitch;
  if (m_spec.plane_symmetric) {
    const double h = 0.5 * (1.0 + cos_phi);
    const double far_deg = kAlphaPeriodDeg - at_deg;
    ca = m_spec.ca_factor * (h * m_alpha.eval(kCA, at_deg, mach) + (1.0 - h) * m_alpha.eval(kCA, far_deg, mach));
    // The yaw slot below aT = 90 deg: the halves' mean, as the beta = +-90 deg rows are (the loader).
    cn_standin = m_spec.cn_factor * 0.5 * (m_alpha.eval(kCN, at_deg, mach) - m_alpha.eval(kCN, far_deg, mach));
    cm_standin = m_spec.cm_factor * 0.5 * (m_alpha.eval(kCmMrp, at_deg, mach) - m_alpha.eval(kCmMrp, far_deg, mach));
  }

  // Yaw cut (alpha = 180 deg): phi = +90 deg is beta = 180 - aT with n_hat = +y, m_hat = -z, so CN = -CY,
  // Cm = -Cn; phi = -90 deg is beta = aT - 180 with n_hat = -y, m_hat = +z, so CN = CY, Cm = Cn. Below
  // aT = 90 deg the beta table has no data and the pitch cut stands in (equal at 90 deg, checked at load).
  double cn_yaw = cn_standin, cm_yaw = cm_standin;
  if (at_deg >= 90.0) {
    const double beta_deg = sin_phi >= 0.0 ? 180.0 - at_deg : at_deg - 180.0;
    const double sign_y = sin_phi >= 0.0 ? -1.0 : 1.0;
    cn_yaw = sign_y * (m_spec.cy_factor * m_beta.eval(kCY, beta_deg, mach));
    cm_yaw = sign_y * (m_spec.cn_beta_factor * m_beta.eval(kCnMrp, beta_deg, mach));
  }

  // Blend with cos^2 phi on the pitch cut and sin^2 phi on the yaw cut; CA has only the pitch cut.
  const double w_pitch = cos_phi * cos_phi, w_yaw = sin_phi * sin_phi;
  const double cn = w_pitch * cn_pitch + w_yaw * cn_yaw;
  const double cm = w_pitch * cm_pitch + w_yaw * cm_yaw;
  // F / (q S) = -CA x_hat - CN n_hat and M_mrp / (q S c) = Cm m_hat: both in / normal to the (x, v) plane.
  *force_coef = Vec3(-ca, -cn * sin_phi, -cn * cos_phi);
  *moment_mrp_coef = Vec3(0.0, cm * cos_phi, -cm * sin_phi);
}

AeroCoefficients CapsuleAero::coefficientsFromDirection(const Vec3& v_hat, double mach) const {
  Vec3 f, m;
  staticCoefficients(v_hat, mach, &f, &m);
  // (r_mrp - r_cg) x F / (q S c), the same transfer loads() applies.
  const Vec3 m_cg = m + (m_spec.moment_reference_m - m_spec.cg_m).cross(f) / m_spec.reference_length_m;
  AeroCoefficients c;
  c.CA = -f.x();
  c.CY = f.y();
  c.CN = -f.z();
  c.Cm = m_cg.y();
  c.Cn = m_cg.z();
  const double rho = std::sqrt(v_hat.y() * v_hat.y() + v_hat.z() * v_hat.z());
  c.Cmq = cmq(std::atan2(rho, v_hat.x()), mach);
  return c;
}

AeroCoefficients CapsuleAero::coefficients(double alpha_rad, double beta_rad, double mach) const {
  return coefficientsFromDirection(freestreamDirection(alpha_rad, beta_rad), mach);
}

Wrench CapsuleAero::loads(const Vec3& v_air_body, const Vec3& omega_body, double density_kgpm3,
                          double speed_of_sound_mps) const {
  Wrench w;
  const double speed = v_air_body.norm();
  if (!(speed > 0.0)) return w;  // no air-relative motion, no load
  const double mach = speed_of_sound_mps > 0.0 ? speed / speed_of_sound_mps : 0.0;
  // Below the lowest table Mach the flow is incompressible and clamping is right; above the highest,
  // the tables do not cover the flight, which an analyst must hear about.
  if (mach > m_alpha.axis(1).back()) {
    m_mach_above_tables("capsule aero: Mach " + formatNumber(mach) + " is above the tables' highest Mach " +
                        formatNumber(m_alpha.axis(1).back()) + " (" + m_alpha.name() + "); held at that Mach (warned once)");
  }
  const double qbar = 0.5 * density_kgpm3 * speed * speed;
  const double s_ref = m_spec.reference_area_m2;
  const double c_ref = m_spec.reference_length_m;
  const Vec3 v_hat = v_air_body / speed;

  // Header: F = q S (-CA x - CN n), M_mrp = q S c Cm m; M_cg = M_mrp + (r_mrp - r_cg) x F (which gives a
  // rolling moment when the CG is off the axis).
  Vec3 f_coef, m_coef;
  staticCoefficients(v_hat, mach, &f_coef, &m_coef);
  w.force = qbar * s_ref * f_coef;
  w.moment = qbar * s_ref * c_ref * m_coef + (m_spec.moment_reference_m - m_spec.cg_m).cross(w.force);

  // Damping q S c (c / 2V) Cmq [0, q, r], written as rho V S c^2 / 4 so that V -> 0 needs no division.
  const double rho_yz = std::sqrt(v_hat.y() * v_hat.y() + v_hat.z() * v_hat.z());
  const double damping_scale = 0.25 * density_kgpm3 * speed * s_ref * c_ref * c_ref;
  w.moment += damping_scale * cmq(std::atan2(rho_yz, v_hat.x()), mach) * Vec3(0.0, omega_body.y(), omega_body.z());
  return w;
}

double CapsuleAero::cmAboutCg(double alpha_rad, double mach) const {
  // beta = 0: phi = 0 (alpha < 180 deg) or 180 deg, the alpha table itself, then the CG transfer.
  return coefficients(alpha_rad, 0.0, mach).Cm;
}

double CapsuleAero::cnAboutCg(double beta_rad, double mach) const {
  // alpha = 180 deg: phi = +-90 deg, the beta table itself (sin(pi) leaves a 1e-32 pitch weight), then
  // the CG transfer, in which a lateral CG offset moves CA(180 - |beta|).
  return coefficients(kPi, beta_rad, mach).Cn;
}

double CapsuleAero::cmq(double alpha_total_rad, double mach) const {
  const double deg = alpha_total_rad * kRadToDeg;
  // A table without a mach column (GridTable's optional axis) ignores `mach`.
  return m_spec.cmq_factor * m_damping.eval(kCmq, deg, mach);
}

}  // namespace chutesim
