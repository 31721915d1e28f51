// Mean wind profile: interpolation, the meteorological direction convention, and the dispersions.
#include "aero/wind_profile.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace chutesim;

namespace {

// Every expected value here is a few arithmetic operations on exact inputs: 1e-12 m/s covers the
// rounding of sin/cos and of the interpolation, and is far below any wrong answer (>= 0.1 m/s).
constexpr double kTol = 1e-12;

WindSpec twoPoints(double z0, double v0, double dir0_deg, double z1, double v1, double dir1_deg) {
  WindSpec spec;
  spec.profile = {{z0, v0, dir0_deg * kDegToRad}, {z1, v1, dir1_deg * kDegToRad}};
  return spec;
}

}  // namespace

TEST_CASE("wind: empty profile is calm, shear ignored") {
  WindSpec spec;
  spec.shear_per_s = 0.01;
  const WindProfile wind(spec);
  CHECK(wind.at(0.0).norm() == 0.0);
  CHECK(wind.at(5000.0).norm() == 0.0);
}

TEST_CASE("wind: direction convention, the air moves away from where it comes from") {
  // A wind FROM north blows toward south (-y); FROM east toward west (-x); FROM south-west toward
  // north-east. ENU: x east, y north.
  struct Case {
    double from_deg;
    double east;
    double north;
  };
  const double h = std::sqrt(0.5);
  for (const Case& c : {Case{0.0, 0.0, -10.0}, Case{90.0, -10.0, 0.0}, Case{180.0, 0.0, 10.0},
                        Case{270.0, 10.0, 0.0}, Case{225.0, 10.0 * h, 10.0 * h}}) {
    CAPTURE(c.from_deg);
    WindSpec spec;
    spec.profile = {{1000.0, 10.0, c.from_deg * kDegToRad}};
    const Vec3 v = WindProfile(spec).at(1000.0);
    CHECK(std::abs(v.x() - c.east) <= kTol);
    CHECK(std::abs(v.y() - c.north) <= kTol);
    CHECK(v.z() == 0.0);
  }
}

TEST_CASE("wind: speed interpolates linearly in altitude") {
  const WindProfile wind(twoPoints(0.0, 4.0, 0.0, 1000.0, 14.0, 0.0));
  // From north: velocity is (0, -speed).
  CHECK(std::abs(wind.at(0.0).y() + 4.0) <= kTol);
  CHECK(std::abs(wind.at(250.0).y() + 6.5) <= kTol);
  CHECK(std::abs(wind.at(500.0).y() + 9.0) <= kTol);
  CHECK(std::abs(wind.at(1000.0).y() + 14.0) <= kTol);
}

TEST_CASE("wind: interpolation between the right pair of several points") {
  WindSpec spec;
  spec.profile = {{0.0, 2.0, 0.0}, {1000.0, 6.0, 0.0}, {3000.0, 10.0, 0.0}, {6000.0, 1.0, 0.0}};
  const WindProfile wind(spec);
  CHECK(std::abs(-wind.at(500.0).y() - 4.0) <= kTol);
  CHECK(std::abs(-wind.at(2000.0).y() - 8.0) <= kTol);
  CHECK(std::abs(-wind.at(3000.0).y() - 10.0) <= kTol);
  CHECK(std::abs(-wind.at(4500.0).y() - 5.5) <= kTol);
}

TEST_CASE("wind: direction goes the short way round through north (350 -> 10 deg)") {
  const WindProfile wind(twoPoints(0.0, 10.0, 350.0, 1000.0, 10.0, 10.0));
  // Halfway is from 0 deg (north), not from 180 deg: velocity (0, -10).
  const Vec3 mid = wind.at(500.0);
  CHECK(std::abs(mid.x()) <= kTol);
  CHECK(std::abs(mid.y() + 10.0) <= kTol);
  // A quarter of the way: from 355 deg.
  const double d = 355.0 * kDegToRad;
  const Vec3 q = wind.at(250.0);
  CHECK(std::abs(q.x() + 10.0 * std::sin(d)) <= kTol);
  CHECK(std::abs(q.y() + 10.0 * std::cos(d)) <= kTol);
  // And the other way round: 10 -> 350 passes north too.
  const Vec3 back = WindProfile(twoPoints(0.0, 10.0, 10.0, 1000.0, 10.0, 350.0)).at(500.0);
  CHECK(std::abs(back.x()) <= kTol);
  CHECK(std::abs(back.y() + 10.0) <= kTol);
}

TEST_CASE("wind: end values hold below the lowest and above the highest point") {
  const WindProfile wind(twoPoints(500.0, 3.0, 90.0, 2000.0, 12.0, 180.0));
  // From east below: (-3, 0); from south above: (0, +12).
  CHECK(std::abs(wind.at(-100.0).x() + 3.0) <= kTol);
  CHECK(std::abs(wind.at(-100.0).y()) <= kTol);
  CHECK(std::abs(wind.at(9000.0).x()) <= kTol);
  CHECK(std::abs(wind.at(9000.0).y() - 12.0) <= kTol);
}

TEST_CASE("wind: speed scale, direction offset and shear") {
  WindSpec spec = twoPoints(100.0, 5.0, 0.0, 1100.0, 5.0, 0.0);
  spec.speed_scale = 2.0;
  spec.direction_offset_rad = 90.0 * kDegToRad;  // from north becomes from east: toward -x
  spec.shear_per_s = 0.002;                      // +2 m/s per km above the lowest point (100 m)
  const WindProfile wind(spec);
  // Below the lowest point: scale and offset, no shear.
  CHECK(std::abs(wind.at(0.0).x() + 10.0) <= kTol);
  CHECK(std::abs(wind.at(0.0).y()) <= kTol);
  // At 600 m: 2 * 5 + 0.002 * 500 = 11 m/s from east.
  CHECK(std::abs(wind.at(600.0).x() + 11.0) <= kTol);
  // Above the highest point the profile holds but the shear keeps growing: 10 + 0.002 * 2900 = 15.8.
  CHECK(std::abs(wind.at(3000.0).x() + 15.8) <= kTol);
  CHECK(std::abs(wind.at(3000.0).y()) <= kTol);
}
