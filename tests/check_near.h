#pragma once
// Tolerance checks for vectors and attitudes, printing both values on failure (in the manner of
// Jolt's CHECK_APPROX_EQUAL). A vector is near when |actual - expected| <= tol (its units); an
// attitude when the rotation from one to the other is at most tol radians, so q and -q, the same
// attitude, are equal.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/vec.h"

namespace chutesim::test {

inline std::string vecText(const Vec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

inline std::string quatText(const Quat& q) {
  std::ostringstream out;
  out.precision(17);
  out << "(w " << q.w() << ", x " << q.x() << ", y " << q.y() << ", z " << q.z() << ")";
  return out.str();
}

// The angle of the rotation that takes attitude b to attitude a, in [0, pi] (q and -q alike).
inline double attitudeAngle(const Quat& a, const Quat& b) {
  const double dot = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace chutesim::test

#define CHECK_NEAR_VEC(actual, expected, tol)                                                          \
  do {                                                                                                 \
    const ::chutesim::Vec3 check_near_a_ = (actual), check_near_e_ = (expected);                       \
    INFO(#actual " = " << ::chutesim::test::vecText(check_near_a_) << ", " #expected " = "              \
                       << ::chutesim::test::vecText(check_near_e_) << ", tol " << (tol));              \
    CHECK((check_near_a_ - check_near_e_).norm() <= (tol));                                            \
  } while (0)

#define CHECK_NEAR_QUAT(actual, expected, tol_rad)                                                     \
  do {                                                                                                 \
    const ::chutesim::Quat check_near_a_ = (actual), check_near_e_ = (expected);                       \
    INFO(#actual " = " << ::chutesim::test::quatText(check_near_a_) << ", " #expected " = "             \
                       << ::chutesim::test::quatText(check_near_e_) << ", tol " << (tol_rad) << " rad"); \
    CHECK(::chutesim::test::attitudeAngle(check_near_a_, check_near_e_) <= (tol_rad));                 \
  } while (0)
