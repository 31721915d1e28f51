#include <doctest/doctest.h>

#include <cmath>

#include "check_near.h"
#include "core/air_angles.h"

using namespace chutesim;

TEST_CASE("air angles: eq. 9 round trip and eq. 32") {
  for (double a_deg : {0.0, 30.0, 147.0, 165.0, 200.0, 300.0}) {
    CAPTURE(a_deg);
    for (double b_deg : {-40.0, 0.0, 0.295, 25.0}) {
      CAPTURE(b_deg);
      const double a = a_deg * kDegToRad, b = b_deg * kDegToRad;
      const AirAngles angles = airAnglesFromBodyVelocity(68.0 * freestreamDirection(a, b));
      // Round-off only: atan2/asin of exact products, a few ulp of 2 pi.
      CHECK(angles.alpha_rad == doctest::Approx(a).epsilon(1e-12));
      CHECK(angles.beta_rad == doctest::Approx(b).epsilon(1e-12));
      CHECK(angles.alpha_total_rad == doctest::Approx(totalAngleOfAttack(a, b)).epsilon(1e-12));
      CHECK(angles.speed_mps == doctest::Approx(68.0));
    }
  }
  // Heat shield forward is total AoA 180 deg (paper IV.A).
  CHECK(airAnglesFromBodyVelocity(Vec3(-1, 0, 0)).alpha_total_rad * kRadToDeg == doctest::Approx(180.0));
}

TEST_CASE("air angles: the eq. 2 sequence maps the freestream axis onto eq. 9") {
  for (double phi_deg : {0.0, 40.0, -120.0}) {
    CAPTURE(phi_deg);
    const Mat3 r = freestreamToBody(phi_deg * kDegToRad, 150.0 * kDegToRad, 10.0 * kDegToRad);
    const Vec3 expected = freestreamDirection(150.0 * kDegToRad, 10.0 * kDegToRad);
    CHECK_NEAR_VEC(r * Vec3::UnitX(), expected, 1e-14);  // bank does not move the freestream axis
    CHECK((r.transpose() * r - Mat3::Identity()).norm() < 1e-14);
  }
}
