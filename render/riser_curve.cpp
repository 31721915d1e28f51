#include "render/riser_curve.h"

#include "render/run_label.h"

#include <algorithm>
#include <cmath>

namespace chutesim::render {

Vec3 riserTensionColor(double tension_N, double full_scale_N) {
  const double s = std::clamp(tension_N / full_scale_N, 0.0, 1.0);
  const Vec3 blue(0.15, 0.35, 1.0), yellow(1.0, 0.9, 0.1), red(0.95, 0.06, 0.04);
  return s < 0.5 ? Vec3(blue + (yellow - blue) * (2.0 * s)) : Vec3(yellow + (red - yellow) * (2.0 * s - 1.0));
}

Vec3 slackRiserColor() { return {0.62, 0.62, 0.62}; }
Vec3 riserContactColor() { return {1.0, 0.0, 0.0}; }

std::vector<Vec3> riserPolyline(const RiserSnapshot& riser, int segments) {
  const Vec3 a = riser.end_a_m, b = riser.end_b_m;
  const Vec3 chord = b - a;
  const double c = chord.norm();
  double sag = 0;
  Vec3 down = -Vec3::UnitZ();
  if (!riser.taut && c > 1e-6 && riser.rest_length_m > c) {
    sag = std::sqrt(3.0 * c * (riser.rest_length_m - c) / 8.0);
    // Down, less its part along the chord; a vertical chord sags sideways (east).
    const Vec3 u = chord / c;
    down -= u * down.dot(u);
    if (down.norm() < 1e-3) down = Vec3::UnitX() - u * u.x();
    down.normalize();
  }
  if (sag <= 0) return {a, b};
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const double s = static_cast<double>(i) / segments;
    points.push_back(a + chord * s + down * (4.0 * sag * s * (1.0 - s)));
  }
  return points;
}

double tensionFullScale(double peak_N) {
  const double kn = std::max(peak_N / 1e3, 1.0);
  const double decade = std::pow(10.0, std::floor(std::log10(kn)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= kn * (1 - 1e-12)) return m * decade * 1e3;
  }
  return 10 * decade * 1e3;
}

}  // namespace chutesim::render
