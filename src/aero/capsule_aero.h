#pragma once
// Capsule aerodynamics from tables: an axisymmetric static model about an on-axis moment reference point
// (MRP), built from the paper's pitch-plane and yaw-plane cuts (sdr-paper.md II.A, eq. 7), plus dynamic
// damping Cmq against total angle of attack. Moments are transferred from the MRP to the CG here.
//
// Body axes: +x from heat shield to apex, y, z as in eq. 9; heat shield forward is alpha = 180 deg.
// Static model (assets/aero/README.md has the derivation). With v_hat the air-relative velocity direction
// in body axes, the total angle of attack aT in [0, pi] (cos aT = v_hat.x, eq. 32) and the aerodynamic roll
// phi = atan2(v_hat.y, v_hat.z):
//   n_hat = (0, sin phi, cos phi)   (the incidence plane's normal direction, in the (x, v_hat) plane)
//   m_hat = (0, cos phi, -sin phi)  (perpendicular to x and to v_hat)
//   F     = q S (-CA x_hat - CN n_hat),   M_mrp = q S c Cm m_hat
// with in-plane coefficients CA, CN, Cm of aT and Mach. M_mrp is perpendicular to x and to the freestream
// (a body of revolution about an on-axis point has no moment about either). For phi = 0 (beta = 0,
// alpha = aT) this is exactly the alpha table's form F = q S [-CA, 0, -CN], M_mrp = q S c [0, Cm, 0].
// In-plane coefficients are blended from the two cuts, cos^2(phi) and sin^2(phi):
//   pitch cut (phi = 0 or 180 deg): the alpha table at alpha = aT (cos phi >= 0) or at alpha = 360 - aT
//     with CN and Cm negated (cos phi < 0); the loader requires the table antisymmetric about 180 deg
//     (CA symmetric), so both give the same values;
//   yaw cut (phi = +-90 deg, aT >= 90 deg): the beta table at beta = +-(180 - aT), CN = -+CY, Cm = -+Cn,
//     CA the pitch cut's; the loader requires CY and Cn odd in beta;
//   below aT = 90 deg (no beta data) the yaw slot takes the pitch cut; the loader requires the beta = +-90
//     rows to equal the alpha = 90 deg row in-plane, so the blend is continuous at aT = 90 deg.
//   At aT = 0 or 180 deg phi is undefined; CN = Cm = 0 there (antisymmetry), so phi = 0 is taken.
// A vehicle symmetric about its pitch plane only (plane_symmetric, issue 18) keeps the beta table odd
// but the alpha table's halves free: the phi = 0 half (alpha = aT) and the phi = 180 deg half
// (alpha = 360 - aT) differ. Then, with h = (1 + cos phi) / 2 the share of the phi = 0 half:
//   CA = h CA(aT) + (1 - h) CA(360 - aT)   (continuous in phi; the pitch cut's CN and Cm switch halves
//     where their weight cos^2 phi is zero);
//   below aT = 90 deg the yaw slot takes the mean of the two halves (in-plane);
//   the loader requires CN = Cm = 0 at alpha 0 and 180 deg (the poles, where phi is undefined) and the
//     beta = 90 deg row equal to the mean of the alpha = 90 and 270 deg rows in-plane (continuity at 90).
// For an axisymmetric table pair this is the axisymmetric model (to round-off).
// Then, with beta = 0 or alpha = 180 deg these give the table layout
//   force  F = q S [-CA, CY, -CN];   moment M_mrp = q S c [Cl, Cm, Cn]   (Cl = 0 about the MRP)
//   M_cg = M_mrp + (r_mrp - r_cg) x F
//   damping M += q S c (c / 2V) Cmq(alpha_total) [0, q, r]
// so heat-shield-forward flight (alpha = 180 deg) has CA < 0: the axial force points to +x.
#include <string>

#include "aero/grid_table.h"
#include "core/log.h"
#include "core/source_loc.h"
#include "core/vec.h"

namespace chutesim {

struct CapsuleAeroSpec {
  std::string static_alpha_table;  // CSV: alpha_deg, mach, CA, CN, Cm
  std::string static_beta_table;   // CSV: beta_deg, mach, CY, Cn
  std::string damping_table;       // CSV: alpha_total_deg, Cmq
  // The vehicle's: no vehicle is assumed (a scene requires each, issue 18).
  double reference_area_m2 = 0;                     // S, m^2
  double reference_length_m = 0;                    // c, m
  Vec3 cg_m = Vec3::Zero();                         // structural frame, m
  Vec3 moment_reference_m = Vec3::Zero();           // structural frame, m
  double cmq_factor = 1.0;                           // scales the Cmq table (dispersion)
  // Symmetric about the pitch plane only (<aero symmetry="plane">): the alpha table's halves are the
  // phi = 0 and phi = 180 deg cuts, free of each other (the loader header explains the blend).
  bool plane_symmetric = false;
  // Dispersion factors on the static coefficients at the MRP, applied before the CG transfer (so a CG
  // offset moves the scaled forces): CA, CN and Cm of the alpha table (pitch cut), CY and Cn of the
  // beta table (yaw cut). Where the pitch cut stands in for the yaw cut (aT < 90 deg) it carries
  // cn_factor and cm_factor. With cn_factor != cy_factor (or cm_factor != cn_beta_factor) the blend
  // steps by the difference at aT = 90 deg, phi != 0 (the tables agree there only unscaled).
  // A factor of exactly 1 changes no bit (x * 1.0 == x in IEEE arithmetic).
  double ca_factor = 1.0;
  double cn_factor = 1.0;
  double cm_factor = 1.0;
  double cy_factor = 1.0;
  double cn_beta_factor = 1.0;
  SourceLoc loc;
};

struct AeroCoefficients {
  double CA = 0, CN = 0, CY = 0;  // force coefficients (see header comment)
  double Cm = 0, Cn = 0;          // static moment coefficients about the CG
  double Cmq = 0;                 // dynamic damping (already scaled by cmq_factor)
};

struct Wrench {
  Vec3 force = Vec3::Zero();   // N, body axes
  Vec3 moment = Vec3::Zero();  // N m about the CG, body axes
};

class CapsuleAero {
 public:
  // Loads and checks the three tables; throws InputError naming the file and line.
  static CapsuleAero load(const CapsuleAeroSpec& spec);
  // The same tables with another spec (a dispersed CG, factors, ...): no file is read again when the
  // table paths are the same; otherwise load(spec).
  CapsuleAero withSpec(const CapsuleAeroSpec& spec) const;

  // Coefficients with the static moments transferred to the CG.
  AeroCoefficients coefficients(double alpha_rad, double beta_rad, double mach) const;

  // Aerodynamic force and moment about the CG in body axes for the air-relative velocity of the CG
  // in body axes (m/s), body rates (rad/s), density and speed of sound.
  Wrench loads(const Vec3& v_air_body, const Vec3& omega_body, double density_kgpm3,
               double speed_of_sound_mps) const;

  // Static pitching moment coefficient about the CG at (alpha, beta = 0) and yawing moment
  // coefficient about the CG at (alpha = 180 deg, beta), for trim and stability analysis.
  double cmAboutCg(double alpha_rad, double mach) const;
  double cnAboutCg(double beta_rad, double mach) const;
  // Cmq at a total angle of attack and Mach: a damping table with a mach column (alpha_total_deg,
  // mach, Cmq) is interpolated in both; one without is the same at every Mach.
  double cmq(double alpha_total_rad, double mach) const;

  const CapsuleAeroSpec& spec() const { return m_spec; }

 private:
  CapsuleAeroSpec m_spec;
  GridTable m_alpha;
  GridTable m_beta;
  GridTable m_damping;
  WarnOnce m_mach_above_tables;

  // Static force F / (q S) and MRP moment M_mrp / (q S c) in body axes for the unit air-relative velocity
  // direction v_hat (see the header comment); no allocation.
  void staticCoefficients(const Vec3& v_hat, double mach, Vec3* force_coef, Vec3* moment_mrp_coef) const;
  // AeroCoefficients about the CG from the static model for a unit velocity direction.
  AeroCoefficients coefficientsFromDirection(const Vec3& v_hat, double mach) const;
};

}  // namespace chutesim
