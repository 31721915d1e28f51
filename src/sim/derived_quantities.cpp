#include "sim/derived_quantities.h"

#include <cmath>
#include <functional>
#include <optional>

#include "aero/atmosphere.h"
#include "core/air_angles.h"
#include "core/bridle.h"

namespace chutesim {
namespace {

using Fn = std::function<double(double)>;

// A bridle's confluence for a pull (bridledArms below), and the Mach -> hang -> descent passes with
// bridles, whose confluence moves with the hang (without, three: the hang barely moves with Mach).
constexpr int kConfluencePasses = 8;
constexpr int kBridledHangPasses = 20;

// Bisection to 1e-12 rad on a bracket where f changes sign.
double bisect(const Fn& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// The zero of f nearest `from`, scanning outward in steps of `step` (signed) up to `span`, whose
// slope has the asked sign (-1 stable, +1 unstable).
std::optional<double> findZero(const Fn& f, double from, double step, double span, int slope_sign) {
  double a = from;
  double fa = f(a);
  for (double travelled = 0; travelled < span; travelled += std::abs(step)) {
    const double b = a + step;
    const double fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      const double lo = std::min(a, b), hi = std::max(a, b);
      const double flo = f(lo);
      const bool rising = flo < 0;
      if ((rising ? 1 : -1) == slope_sign) return bisect(f, lo, hi);
    }
    a = b;
    fa = fb;
  }
  return std::nullopt;
}

// Stable zero nearest `guess`: scan both ways, keep the closer.
double stableZeroNear(const Fn& f, double guess, double span) {
  const double step = 0.25 * kDegToRad;
  const auto up = findZero(f, guess, step, span, -1);
  const auto down = findZero(f, guess, -step, span, -1);
  if (up && down) return std::abs(*up - guess) < std::abs(*down - guess) ? *up : *down;
  if (up) return *up;
  if (down) return *down;
  return guess;
}

// The heat-shield-forward trim of the scene's own tables: the stable zero of Cm about the CG nearest
// alpha = 180 deg (heat shield straight into the wind), within 90 deg of it. It is then searched again
// from the multiple of 15 deg nearest it, with the scan used before issue 18 (which always started at
// the Orion-like 165 deg): the bisection's bracket, and so the last bits of the trim, then depend only
// on the tables, and the Orion-like scenes, dispersed or not (their trims lie within 7.5 deg of 165),
// keep their figures bit for bit. Should that second search find another zero, the first one stands.
double heatShieldForwardTrim(const Fn& cm) {
  const double coarse = stableZeroNear(cm, kPi, 90.0 * kDegToRad);
  const double start_deg = 15.0 * std::round(coarse * kRadToDeg / 15.0);
  const double fine = stableZeroNear(cm, start_deg * kDegToRad, 60.0 * kDegToRad);
  return std::abs(fine - coarse) < kDegToRad ? fine : coarse;
}

double slopeAt(const Fn& f, double x) {
  const double h = 0.01 * kDegToRad;  // inside one table cell, so the difference is the cell slope
  return (f(x + h) - f(x - h)) / (2 * h);
}

}  // namespace

DerivedQuantities deriveQuantities(const ScenarioSpec& scene, const CapsuleAero& aero) {
  DerivedQuantities d;
  const VehicleSpec& v = scene.vehicle;
  const double s = v.aero.reference_area_m2;
  const double c = v.aero.reference_length_m;
  const Atmosphere atmosphere(scene.atmosphere);
  d.window_altitude_m = scene.sequence.window.open_altitude_m;
  const AirState air = atmosphere.at(d.window_altitude_m);

  // Deployed drogues: their full-open drag areas, masses and lever arms R = attach - CG; a bridled
  // drogue's from its confluence, which depends on where the riser pulls (bridledArms below).
  double canopy_mass = 0;
  std::vector<std::pair<Vec3, double>> arms;  // (R, CdS)
  struct Bridled {
    std::size_t arm;  // in arms
    const ParachuteSpec* parachute;
    std::size_t canopy;
    Bridle bridle;    // structural frame
  };
  std::vector<Bridled> bridled;
  for (const ParachuteSpec& p : scene.parachutes) {
    if (p.kind != ParachuteKind::kDrogue) continue;
    for (size_t i = 0; i < p.attach_m.size(); ++i) {
      bool failed = false;
      // A drogue that never deployed is left out: the flight software is given the drogues that fly
      // (eq. 10's (CdS)_chute). The other failure modes happen in flight, unannounced: it still counts them.
      for (const FailureSpec& f : scene.failures) {
        failed |= f.mode == "no_deploy" && f.parachute == p.name && f.index == static_cast<int>(i);
      }
      if (failed) continue;
      const double cds = p.stages.empty() ? 0.0 : p.stages.back().drag_area_m2;
      if (!p.legs(i).empty()) bridled.push_back({arms.size(), &p, i, Bridle(p.bridle(i, Vec3::Zero()))});
      arms.emplace_back(p.attach_m[i] - v.cg(), cds);
      canopy_mass += p.canopy_mass_kg;
      d.drogue_drag_area_m2 += cds;
    }
  }
  d.drogues = static_cast<int>(arms.size());
  // A bridled drogue's arm with its riser pulling along `drag_dir` (body axes, from the capsule toward
  // the drogue): its confluence c = projection of c + L drag_dir, the drogue a riser's length L
  // downstream of it. The map contracts by about leg / L (a leg's sphere turns by the far end's
  // angle), so a few passes from the attach point reach round-off. The hang is sensitive to it: the
  // riser's line passes within a few centimetres of the CG at the hang.
  const auto bridledArms = [&](const Vec3& drag_dir) {
    for (const Bridled& b : bridled) {
      const ParachuteSpec& p = *b.parachute;
      Vec3 confluence = p.attach_m[b.canopy];
      for (int pass = 0; pass < kConfluencePasses; ++pass) {
        if (const std::optional<Vec3> next = b.bridle.confluence(confluence + p.riser.length_m * drag_dir)) confluence = *next;
      }
      arms[b.arm].first = confluence - v.cg();
    }
  };
  // The lever arm of the drogues' resultant: each drogue's R weighted by its share of the drag area
  // (issue 18: unequal drogues pull unequally; the plain mean treated a small drogue as a large one).
  // For equal drogues the weights are 1/2 or 1, exact in binary: the Orion scenes' figures are
  // bit-identical to the plain mean's.
  const auto meanArm = [&] {
    Vec3 mean_arm = Vec3::Zero();
    d.attach_radius_m = 0;
    for (const auto& [r, cds] : arms) {
      const double w = d.drogue_drag_area_m2 > 0 ? cds / d.drogue_drag_area_m2 : 1.0 / static_cast<double>(arms.size());
      d.attach_radius_m += w * r.norm();
      mean_arm += w * r;
    }
    d.attach_arm_m = mean_arm;
    // eq. 11-12: R = -|R| [cos a_hang, 0, sin a_hang] in the pitch plane.
    d.attach_alpha_deg = wrapTwoPi(std::atan2(-mean_arm.z(), -mean_arm.x())) * kRadToDeg;
  };
  meanArm();
  // A first guess for a bridle: the riser pulling straight away from the CG through the attach points.
  if (!bridled.empty()) {
    bridledArms(d.attach_arm_m.normalized());
    meanArm();
  }

  // Iterate Mach -> hang -> descent twice; the hang barely moves with Mach.
  double mach = 0.2;
  double hang = 0.0;  // rad, set by each pass below
  const auto riser_moment = [&](double alpha) {  // pitching moment per unit q, eq. 7 and 10
    const Vec3 drag_dir = -freestreamDirection(alpha, 0.0);
    double m = 0;
    for (const auto& [r, cds] : arms) m += r.cross(cds * drag_dir).y();
    return m;
  };
  const int passes = bridled.empty() ? 3 : kBridledHangPasses;
  for (int iter = 0; iter < passes; ++iter) {
    const Fn cm = [&](double a) { return aero.cmAboutCg(a, mach); };
    d.trim_alpha_deg = heatShieldForwardTrim(cm) * kRadToDeg;
    if (d.drogues > 0) {
      const Fn total = [&](double a) { return s * c * aero.cmAboutCg(a, mach) + riser_moment(a); };
      hang = stableZeroNear(total, d.attach_alpha_deg * kDegToRad, 60.0 * kDegToRad);
      // A bridle's confluence where the riser pulls in that hang (downstream), for the next pass.
      if (!bridled.empty()) {
        bridledArms(-freestreamDirection(hang, 0.0));
        meanArm();
      }
    } else {
      hang = d.trim_alpha_deg * kDegToRad;
    }
    // Capsule drag coefficient along the freestream at the hang attitude.
    const AeroCoefficients k = aero.coefficients(hang, 0.0, mach);
    const Vec3 u = freestreamDirection(hang, 0.0);
    const double cd_capsule = -(Vec3(-k.CA, k.CY, -k.CN)).dot(u);
    const double weight = (v.mass_kg + canopy_mass) * scene.gravity_mps2;
    d.descent_speed_mps =
        std::sqrt(2.0 * weight / (air.density_kgpm3 * (d.drogue_drag_area_m2 + s * cd_capsule)));
    mach = d.descent_speed_mps / air.speed_of_sound_mps;
  }
  d.hang_alpha_deg = hang * kRadToDeg;
  d.mach = mach;
  d.qbar_Pa = 0.5 * air.density_kgpm3 * d.descent_speed_mps * d.descent_speed_mps;

  const Fn cm = [&](double a) { return aero.cmAboutCg(a, mach); };
  const Fn cn = [&](double b) { return aero.cnAboutCg(b, mach); };
  const double trim = d.trim_alpha_deg * kDegToRad;
  d.cm_alpha_per_rad = slopeAt(cm, trim);
  const double beta_trim = stableZeroNear(cn, 0.0, 30.0 * kDegToRad);
  d.trim_beta_deg = beta_trim * kRadToDeg;
  d.cn_beta_per_rad = slopeAt(cn, beta_trim);
  const auto low = findZero(cm, trim, -0.25 * kDegToRad, 175.0 * kDegToRad, +1);
  const auto high = findZero(cm, trim, 0.25 * kDegToRad, 175.0 * kDegToRad, +1);
  d.stability_limit_low_deg = low ? *low * kRadToDeg : 0.0;
  d.stability_limit_high_deg = high ? *high * kRadToDeg : 0.0;
  if (low) {
    const Fn cm_wrapped = [&](double a) { return aero.cmAboutCg(wrapTwoPi(a), mach); };
    const auto apex = findZero(cm_wrapped, *low, -0.25 * kDegToRad, 180.0 * kDegToRad, -1);
    d.apex_trim_alpha_deg = apex ? wrapTwoPi(*apex) * kRadToDeg : 0.0;
  }

  // eq. 25-26. The paper's A and C with the constant slopes at trim and the equilibrium hang angle.
  const double q = d.qbar_Pa;
  const double ixx = v.inertia_kgm2(0, 0), iyy = v.inertia_kgm2(1, 1), izz = v.inertia_kgm2(2, 2);
  const auto periods = [&](double cds, double alpha_ref, double* t_alpha, double* t_beta) {
    const double qcr = q * cds * d.attach_radius_m;
    const double a = qcr / iyy - q * s * c * d.cm_alpha_per_rad / iyy;
    const double cc = qcr * std::pow(std::sin(alpha_ref), 2) / ixx +
                      qcr * std::pow(std::cos(alpha_ref), 2) / izz +
                      q * s * c * d.cn_beta_per_rad * std::cos(alpha_ref) / izz;
    *t_alpha = a > 0 ? 2 * kPi / std::sqrt(a) : INFINITY;
    *t_beta = cc > 0 ? 2 * kPi / std::sqrt(cc) : INFINITY;
  };
  // Under the drogues the beta equation is linearised about the hang angle (eq. 24); in free flight
  // about the trim, where no riser holds the vehicle.
  periods(d.drogue_drag_area_m2, hang, &d.period_alpha_s, &d.period_beta_s);
  periods(0.0, trim, &d.period_free_alpha_s, &d.period_free_beta_s);
  return d;
}

}  // namespace chutesim
