// Navigation modes against hand-computed air data.
#include <doctest/doctest.h>

#include <cmath>

#include "core/air_angles.h"
#include "nav/navigation.h"

using namespace chutesim;

namespace {
// A capsule falling at 68 m/s, hanging at alpha 147 deg, in a 15 m/s wind from the west.
NavTruth fallingCapsule() {
  NavTruth t;
  t.t_s = 60.0;
  t.position_m = Vec3(100.0, -50.0, 2400.0);
  t.air_motion_mps = Vec3(15.0, 0.0, 0.0);
  // Body attitude such that the true air-relative velocity (0, 0, -68) sits at alpha 147, beta 0:
  // build it from the freestream frame (x down, z horizontal).
  const double a = 147.0 * kDegToRad;
  Mat3 world_from_fs;
  world_from_fs.col(0) = Vec3(0, 0, -1);
  world_from_fs.col(1) = Vec3(0, 1, 0);
  world_from_fs.col(2) = Vec3(1, 0, 0);
  t.attitude = Quat(Mat3(world_from_fs * freestreamToBody(0.0, a, 0.0).transpose()));
  t.velocity_mps = Vec3(0, 0, -68.0) + t.air_motion_mps;
  t.rates_body_radps = Vec3(0.1, -0.2, 0.3);
  t.density_kgpm3 = 0.97;
  return t;
}
}  // namespace

TEST_CASE("navigation: perfect mode reproduces the true air data") {
  const NavTruth truth = fallingCapsule();
  NavigationConfig config;
  config.air_data_known = true;
  const sdr::NavState nav = Navigation(config).navigate(truth);
  // Round-off only: a rotation and its inverse.
  CHECK(nav.alpha_rad * kRadToDeg == doctest::Approx(147.0).epsilon(1e-12));
  CHECK(std::abs(nav.beta_rad) < 1e-12);
  CHECK(nav.vinf_mps == doctest::Approx(68.0).epsilon(1e-12));
  CHECK(nav.qbar_Pa == doctest::Approx(0.5 * 0.97 * 68.0 * 68.0).epsilon(1e-12));
  CHECK(nav.altitude_m == 2400.0);
  CHECK(nav.q_radps == -0.2);
}

TEST_CASE("navigation: wind-unaware air data see the inertial velocity, not the air's") {
  const NavTruth truth = fallingCapsule();
  const sdr::NavState nav = Navigation(NavigationConfig{}).navigate(truth);
  // The inertial velocity (15, 0, -68) differs from the air-relative (0, 0, -68) by the wind: the
  // navigated speed and angles are those of the inertial velocity (paper IV.A: errors up to 20 deg).
  CHECK(nav.vinf_mps == doctest::Approx(std::hypot(15.0, 68.0)).epsilon(1e-12));
  const double tilt = std::atan2(15.0, 68.0) * kRadToDeg;  // 12.4 deg, in the pitch plane here
  CHECK(std::abs(nav.alpha_rad * kRadToDeg - 147.0) == doctest::Approx(tilt).epsilon(1e-9));
  // qbar from the onboard standard atmosphere at the navigated altitude, not the true density.
  CHECK(nav.qbar_Pa == doctest::Approx(0.5 * Atmosphere().at(2400.0).density_kgpm3 * nav.vinf_mps * nav.vinf_mps).epsilon(1e-12));
}

TEST_CASE("navigation: constant position and velocity errors enter as given") {
  NavTruth truth = fallingCapsule();
  truth.air_motion_mps = Vec3::Zero();
  truth.velocity_mps = Vec3(0, 0, -68.0);
  NavigationConfig config;
  config.position_error_m = Vec3(1500, 1500, 1000);  // paper IV.C GPS-loss magnitudes
  config.velocity_error_mps = Vec3(0, 0, 4);
  const sdr::NavState nav = Navigation(config).navigate(truth);
  CHECK(nav.altitude_m == 3400.0);
  CHECK(nav.vinf_mps == doctest::Approx(64.0).epsilon(1e-12));
  CHECK(nav.qbar_Pa == doctest::Approx(0.5 * Atmosphere().at(3400.0).density_kgpm3 * 64.0 * 64.0).epsilon(1e-12));
}
