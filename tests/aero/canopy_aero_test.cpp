// The canopy's air loads (aero/canopy_aero.h) against their closed forms.
#include "aero/canopy_aero.h"
#include "check_near.h"
#include "strict_test.h"

#include <doctest/doctest.h>

#include <cmath>

#include "chutesim/math_constants.h"

using namespace chutesim;

TEST_CASE("canopy drag is q CdS against the air-relative velocity") {
  const double rho = 0.9, cds = 21.0;
  const Vec3 v_rel(30.0, -40.0, 0.0);  // 50 m/s
  const Vec3 f = canopyDrag(rho, v_rel.norm(), cds, v_rel);
  const double q = 0.5 * rho * 50.0 * 50.0;
  // Relative tolerance of a few ulps: the product is formed in another order than q CdS.
  CHECK(f.norm() == doctest::Approx(q * cds).epsilon(1e-14));
  CHECK_NEAR_VEC(f.normalized(), -v_rel.normalized(), 1e-15);
  CHECK(canopyDrag(rho, 0.0, cds, Vec3::Zero()).norm() == 0.0);
}

TEST_CASE("apparent mass: k rho (pi/6) D^3 when open, f^1.5 of it while filling, clamped outside [0, 1]") {
  const double k = 0.5, rho = 1.1, d = 7.0;
  const double full = k * rho * kPi / 6.0 * d * d * d;
  CHECK(apparentMass(k, rho, d, 1.0) == doctest::Approx(full).epsilon(1e-14));
  CHECK(apparentMass(k, rho, d, 0.25) == doctest::Approx(full * 0.125).epsilon(1e-14));  // 0.25^1.5
  CHECK(apparentMass(k, rho, d, 0.0) == 0.0);
  CHECK(apparentMass(k, rho, d, 2.0) == apparentMass(k, rho, d, 1.0));
  CHECK(apparentMass(k, rho, d, -1.0) == 0.0);
}

TEST_CASE("entrained momentum: the added mass per second times the air-relative velocity") {
  const Vec3 v_rel(0.0, 0.0, 60.0);
  CHECK_NEAR_VEC(entrainedMomentumRate(10.0, 12.0, 0.002, v_rel), Vec3(0.0, 0.0, 1000.0 * 60.0), 1e-9);
  CHECK(entrainedMomentumRate(5.0, 5.0, 0.002, v_rel).norm() == 0.0);
  // Air shed (deflation) pushes the other way.
  CHECK(entrainedMomentumRate(12.0, 10.0, 0.002, v_rel).z() < 0.0);
}

TEST_CASE("spin damping opposes the spin about the axis only, in proportion to q CdS D^2") {
  const double rho = 1.0, speed = 40.0, cds = 20.0, dp = 6.0, k = 0.1;
  const Vec3 axis(0, 0, 1);
  const Vec3 spin(0.3, -0.2, 2.0);  // rad/s; only the z part spins about the axis
  const Vec3 m = spinDampingTorque(rho, speed, cds, dp, k, spin, axis);
  const double c = 0.25 * rho * speed * cds * dp * dp * k;
  CHECK_NEAR_VEC(m, Vec3(0, 0, -c * 2.0), 1e-9);
  CHECK(spinDampingTorque(rho, speed, cds, dp, k, Vec3(1.0, 0.5, 0.0), axis).norm() == 0.0);
  // Linear in the airspeed: 1/4 rho |v| CdS D^2 k.
  CHECK(spinDampingTorque(rho, 2 * speed, cds, dp, k, spin, axis).z() == doctest::Approx(2.0 * m.z()).epsilon(1e-14));
}
