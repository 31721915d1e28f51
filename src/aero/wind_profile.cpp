// Mean wind profile: speed and meteorological direction against altitude, linear between points,
// the end values held outside, direction interpolated along the shorter arc. Output is the velocity
// of the air in world ENU axes (x east, y north, z up).
#include "aero/wind_profile.h"

#include <algorithm>
#include <cmath>

namespace chutesim {
namespace {

// Wraps an angle difference into [-pi, pi), so interpolation goes the short way round.
double wrapPi(double a_rad) {
  const double twoPi = 2.0 * kPi;
  double w = std::fmod(a_rad + kPi, twoPi);
  if (w < 0.0) w += twoPi;
  return w - kPi;
}

}  // namespace

WindProfile::WindProfile(const WindSpec& spec) : m_spec(spec) {}

Vec3 WindProfile::at(double altitude_m) const {
  const std::vector<WindPoint>& p = m_spec.profile;
  if (p.empty()) return Vec3::Zero();  // calm; shear has no reference point to start from

  // Speed and direction from the bracketing points; the end values hold beyond the ends.
  double speed = 0.0;
  double fromDir = 0.0;
  if (altitude_m <= p.front().altitude_m) {
    speed = p.front().speed_mps;
    fromDir = p.front().direction_from_rad;
  } else if (altitude_m >= p.back().altitude_m) {
    speed = p.back().speed_mps;
    fromDir = p.back().direction_from_rad;
  } else {
    // First point strictly above the altitude; its predecessor is at or below it.
    const auto hi = std::upper_bound(p.begin(), p.end(), altitude_m,
                                     [](double z, const WindPoint& w) { return z < w.altitude_m; });
    const auto lo = hi - 1;
    const double span = hi->altitude_m - lo->altitude_m;
    const double t = span > 0.0 ? (altitude_m - lo->altitude_m) / span : 0.0;
    speed = lo->speed_mps + t * (hi->speed_mps - lo->speed_mps);
    fromDir = lo->direction_from_rad + t * wrapPi(hi->direction_from_rad - lo->direction_from_rad);
  }

  // Dispersions: scale the speed, rotate the direction, add the linear shear above the lowest point.
  speed *= m_spec.speed_scale;
  const double above = altitude_m - p.front().altitude_m;
  if (above > 0.0) speed += m_spec.shear_per_s * above;
  speed = std::max(speed, 0.0);  // a negative shear can slow the wind to calm, not reverse it
  fromDir += m_spec.direction_offset_rad;

  // The air moves toward fromDir + 180 deg; a heading psi clockwise from north is (sin psi, cos psi)
  // in (east, north), so the velocity is -speed (sin fromDir, cos fromDir).
  return Vec3(-speed * std::sin(fromDir), -speed * std::cos(fromDir), 0.0);
}

}  // namespace chutesim
