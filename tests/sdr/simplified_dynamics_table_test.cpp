// REQ-PRED-9: the static tables of the simplified dynamics (Cm(alpha), Cn(beta)): linear between
// nodes, clamped at the ends, or wrapped into [x0, x0 + 2 pi) when periodic; no allocation.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "counting_allocator.h"
#include "chutesim/sdr/simplified_dynamics.h"

using namespace chutesim::sdr;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

StaticTable threePoints() {
  StaticTable t;
  t.n = 3;
  t.x[0] = -1.0, t.x[1] = 0.0, t.x[2] = 2.0;
  t.y[0] = 4.0, t.y[1] = 0.0, t.y[2] = 1.0;
  return t;
}

// A periodic 0..360 deg table at 0.5 deg (721 nodes, the last one the first one a period later)
// of sin(alpha), so that values between nodes are known to the chord's sag.
StaticTable fullCircle() {
  StaticTable t;
  t.n = kMaxTablePoints;
  t.periodic = true;
  for (int i = 0; i < t.n; ++i) {
    t.x[i] = 0.5 * i * kDeg;
    t.y[i] = std::sin(t.x[i]);
  }
  return t;
}
}  // namespace

TEST_CASE("REQ-PRED-9 static table: linear between nodes, exact at nodes, clamped at the ends") {
  const StaticTable t = threePoints();
  // Interpolation is exact arithmetic on these values: tolerances are rounding (1e-15).
  CHECK(t.eval(-1.0) == doctest::Approx(4.0).epsilon(1e-15));
  CHECK(t.eval(0.0) == doctest::Approx(0.0).epsilon(1e-15));
  CHECK(t.eval(2.0) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(t.eval(-0.5) == doctest::Approx(2.0).epsilon(1e-15));
  CHECK(t.eval(-0.25) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(t.eval(1.0) == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(t.eval(1.5) == doctest::Approx(0.75).epsilon(1e-15));
  CHECK(t.eval(-10.0) == 4.0);
  CHECK(t.eval(10.0) == 1.0);
  CHECK(t.eval(1e300) == 1.0);
  CHECK(t.eval(-std::numeric_limits<double>::infinity()) == 4.0);
  CHECK(std::isnan(t.eval(std::numeric_limits<double>::quiet_NaN())));
  StaticTable empty;
  CHECK(empty.eval(1.0) == 0.0);
  StaticTable one;
  one.n = 1;
  one.y[0] = 3.0;
  CHECK(one.eval(-5.0) == 3.0);
}

TEST_CASE("REQ-PRED-9 static table: periodic tables wrap into one period") {
  const StaticTable t = fullCircle();
  // At the nodes: the sampled values; between: the chord of sin over 0.5 deg, within its sag
  // (h^2/8 max|sin''| = (0.5 deg)^2 / 8 ~ 1e-5).
  CHECK(t.eval(30.0 * kDeg) == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(t.eval(30.25 * kDeg) == doctest::Approx(std::sin(30.25 * kDeg)).epsilon(1e-5));
  // Outside [0, 2 pi): wrapped, to rounding of the wrap (1e-12).
  CHECK(t.eval(-30.0 * kDeg) == doctest::Approx(-0.5).epsilon(1e-12));
  CHECK(t.eval(390.0 * kDeg) == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(t.eval(-720.0 * kDeg + 1e-3) == doctest::Approx(t.eval(1e-3)).epsilon(1e-12));
  CHECK(t.eval(2.0 * kPi) == doctest::Approx(0.0).scale(1.0).epsilon(1e-12));
  CHECK(std::isnan(t.eval(std::numeric_limits<double>::infinity())));
  // A periodic table without the closing node (0 .. 270 deg by 90): past the last node it
  // interpolates toward the first node one period later.
  StaticTable open;
  open.periodic = true;
  open.n = 4;
  for (int i = 0; i < 4; ++i) open.x[i] = 0.5 * kPi * i;
  open.y[0] = 0.0, open.y[1] = 1.0, open.y[2] = 2.0, open.y[3] = 3.0;
  CHECK(open.eval(1.75 * kPi) == doctest::Approx(1.5).epsilon(1e-12));  // halfway 3 -> 0
  CHECK(open.eval(-0.25 * kPi) == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(open.eval(0.25 * kPi) == doctest::Approx(0.5).epsilon(1e-12));
}

TEST_CASE("REQ-PRED-9 static table: no allocation") {
  const StaticTable t = fullCircle();
  const std::size_t before = chutesim::test::allocationCount();
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += t.eval(0.001 * i - 20.0);
  CHECK(chutesim::test::allocationCount() == before);
  CHECK(std::isfinite(sum));
}

TEST_CASE("REQ-PRED-2 static table: the O(1) lookup of an evenly spaced grid equals the binary search") {
  // finalize() only changes how the interval is found, so the values must be bit-identical.
  StaticTable searched;
  searched.n = 720;
  searched.periodic = true;
  for (int i = 0; i < searched.n; ++i) {
    searched.x[static_cast<size_t>(i)] = i * 0.5 * 3.14159265358979323846 / 180.0;
    searched.y[static_cast<size_t>(i)] = std::sin(3.0 * searched.x[static_cast<size_t>(i)]) + 0.01 * i;
  }
  StaticTable indexed = searched;
  indexed.finalize();
  REQUIRE(indexed.uniform_dx > 0);
  CHECK(searched.uniform_dx == 0);
  for (int k = -2000; k <= 9000; ++k) {
    const double x = k * 0.000937;  // not on the nodes, across several periods and negative angles
    CHECK(indexed.eval(x) == searched.eval(x));
  }
  // An uneven grid is left to the binary search.
  StaticTable uneven = searched;
  uneven.x[100] += 1e-4;
  uneven.finalize();
  CHECK(uneven.uniform_dx == 0);
}
