// The riser line's block-tridiagonal elimination (physics/block_tridiagonal.h) against Eigen's
// dense LU with partial pivoting of the same system, an independent solver: on random block
// diagonally dominant systems, and with rows past `coupled` left as the identity rows a line's
// nodes in the bag give it.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "physics/block_tridiagonal.h"

using namespace chutesim;

namespace {

Mat3 randomBlock(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);  // test inputs only
  Mat3 m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = scale * u(rng);
  }
  return m;
}

struct System {
  BlockTridiagonal blocks;
  Eigen::MatrixXd dense;
  Eigen::VectorXd rhs;
};

// Off-diagonal blocks of norm below 1 and diagonal blocks of 10 I plus noise: block diagonally
// dominant, as a line's systems are (mass plus the springs' own stiffness on the diagonal). Rows
// from `coupled` on are identity rows that couple to nothing.
System randomSystem(int n, int coupled, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  System s;
  s.blocks.resize(n);
  s.dense = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  s.rhs = Eigen::VectorXd::Zero(3 * n);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int i = 0; i < n; ++i) {
    const bool inside = i < coupled;
    const Mat3 diag = inside ? Mat3(10.0 * Mat3::Identity() + randomBlock(rng, 1.0)) : Mat3::Identity();
    const Mat3 lower = inside && i > 0 ? randomBlock(rng, 0.3) : Mat3::Zero();
    const Mat3 upper = inside && i + 1 < coupled ? randomBlock(rng, 0.3) : Mat3::Zero();
    const Vec3 r(u(rng), u(rng), u(rng));
    s.blocks.diag(i) = diag;
    s.blocks.lower(i) = lower;
    s.blocks.upper(i) = upper;
    s.blocks.rhs(i) = r;
    s.dense.block<3, 3>(3 * i, 3 * i) = diag;
    if (i > 0) s.dense.block<3, 3>(3 * i, 3 * (i - 1)) = lower;
    if (i + 1 < n) s.dense.block<3, 3>(3 * i, 3 * (i + 1)) = upper;
    s.rhs.segment<3>(3 * i) = r;
  }
  return s;
}

// The largest difference between the elimination's solution and the dense solver's.
double worstDifference(System& s, int coupled) {
  std::vector<Vec3> x;
  s.blocks.solve(x, coupled);
  const Eigen::VectorXd exact = s.dense.partialPivLu().solve(s.rhs);
  REQUIRE(x.size() * 3 == static_cast<size_t>(exact.size()));
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, (x[i] - exact.segment<3>(3 * static_cast<Eigen::Index>(i))).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

// Both are backward stable on a system conditioned this well (its solution is of order 1), so they
// agree to a small multiple of the unit round-off times the system's size.
constexpr double kAgreement = 1e-12;

TEST_CASE("block tridiagonal: the elimination solves random block diagonally dominant systems as a dense LU does") {
  for (const int n : {1, 2, 3, 17, 81}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      System s = randomSystem(n, n, seed);
      CAPTURE(n);
      CAPTURE(seed);
      CHECK(worstDifference(s, n) < kAgreement);
    }
  }
}

TEST_CASE("block tridiagonal: rows past the coupled ones are identity rows, their x is their rhs") {
  for (const int coupled : {1, 5, 40}) {
    System s = randomSystem(41, coupled, 7);
    CAPTURE(coupled);
    CHECK(worstDifference(s, coupled) < kAgreement);
    std::vector<Vec3> x;
    s.blocks.solve(x, coupled);
    for (int i = coupled; i < 41; ++i) CHECK(x[static_cast<size_t>(i)] == s.blocks.rhs(i));
  }
  // And the elimination stops there: a nonzero coupling past `coupled` is not read.
  System s = randomSystem(10, 4, 3);
  std::vector<Vec3> before;
  s.blocks.solve(before, 4);
  s.blocks.lower(6) = Mat3::Constant(100.0);
  s.blocks.diag(8) = Mat3::Constant(3.0);
  std::vector<Vec3> after;
  s.blocks.solve(after, 4);
  for (size_t i = 0; i < before.size(); ++i) CHECK(before[i] == after[i]);
}
