#include "sim/canopy.h"

#include <algorithm>
#include <cmath>

namespace chutesim {

double apparentMass(const ParachuteSpec& spec, double density, double inflation_fraction) {
  const double f = std::clamp(inflation_fraction, 0.0, 1.0);
  const double dp = spec.nominal_diameter_m * spec.inflated_diameter_ratio;
  return spec.apparent_mass_coeff * density * (kPi / 6.0) * dp * dp * dp * f * std::sqrt(f);
}

}  // namespace chutesim
