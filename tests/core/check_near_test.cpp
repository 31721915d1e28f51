// The tolerance helpers of tests/check_near.h: a rotation's angle is measured between attitudes,
// q and -q are one attitude, and a vector's distance is its Euclidean norm.
#include <doctest/doctest.h>

#include "check_near.h"

using namespace chutesim;

TEST_CASE("check_near: attitude angles, q and -q alike") {
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const Quat minus_q(-q.w(), -q.x(), -q.y(), -q.z());
  CHECK(test::attitudeAngle(q, minus_q) < 1e-7);  // acos near 1 leaves sqrt(2 ulp), about 2e-8
  const Quat turned = q * Quat(Eigen::AngleAxisd(1e-3, Vec3::UnitY()));
  CHECK(test::attitudeAngle(turned, q) == doctest::Approx(1e-3).epsilon(1e-6));
  CHECK(test::attitudeAngle(Quat(Eigen::AngleAxisd(3.0, Vec3::UnitZ())), Quat::Identity()) == doctest::Approx(3.0));
  CHECK_NEAR_QUAT(minus_q, q, 1e-7);
  CHECK_NEAR_QUAT(turned, q, 1.01e-3);
  CHECK_NEAR_VEC(Vec3(1, 2, 3) + Vec3(0, 0, 1e-9), Vec3(1, 2, 3), 1.01e-9);
}
