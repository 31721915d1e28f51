#include <doctest/doctest.h>

#include "core/units.h"

using namespace chutesim;

TEST_CASE("units: imperial conversions match their exact definitions") {
  // Exact by definition (NIST SP 811): 1 ft = 0.3048 m, 1 lb = 0.45359237 kg.
  CHECK(lookupUnit("ft")->toSi == doctest::Approx(0.3048).epsilon(1e-15));
  CHECK(lookupUnit("lb")->toSi == doctest::Approx(0.45359237).epsilon(1e-15));
  // 1 psf = 1 lbf / ft^2 = 47.880259 Pa (NIST SP 811 B.8).
  CHECK(lookupUnit("psf")->toSi == doctest::Approx(47.880259).epsilon(1e-8));
  CHECK(lookupUnit("psf")->dimension == Dimension::kPressure);
  CHECK(lookupUnit("deg")->dimension == Dimension::kAngle);
  CHECK_FALSE(lookupUnit("furlong").has_value());
}
