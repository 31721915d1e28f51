#include "aero/canopy_aero.h"

#include <algorithm>
#include <cmath>

#include "chutesim/math_constants.h"

namespace chutesim {

Vec3 canopyDrag(double density, double speed, double drag_area, const Vec3& v_rel) {
  return -0.5 * density * speed * drag_area * v_rel;
}

double apparentMass(double coefficient, double density, double full_diameter, double inflation_fraction) {
  const double f = std::clamp(inflation_fraction, 0.0, 1.0);
  const double dp = full_diameter;
  return coefficient * density * (kPi / 6.0) * dp * dp * dp * f * std::sqrt(f);
}

Vec3 entrainedMomentumRate(double before, double after, double h, const Vec3& v_rel) {
  return (after - before) / h * v_rel;
}

Vec3 spinDampingTorque(double density, double speed, double drag_area, double dp, double spin_damping,
                       const Vec3& omega_world, const Vec3& axis) {
  const double coeff = 0.25 * density * speed * drag_area * dp * dp * spin_damping;
  return -coeff * omega_world.dot(axis) * axis;
}

}  // namespace chutesim
