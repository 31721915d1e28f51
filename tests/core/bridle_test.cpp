// The bridle's geometry (core/bridle.h, issue 18) against independent results: the confluence
// against Dykstra's alternating projections (a different algorithm for the projection on an
// intersection of convex sets), the legs' tensions against the closed form of a symmetric bridle,
// and the force and moment balance of the massless confluence.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/bridle.h"
#include "core/splitmix64.h"

using namespace chutesim;

namespace {

double uniform(std::uint64_t& state, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(splitMix64Next(state) >> 11) * 0x1.0p-53;
}

// Dykstra's algorithm (Boyle and Dykstra 1986): cyclic projections on each ball with the
// corrections that make the limit the projection on the intersection, not just a point of it.
Vec3 dykstra(const std::vector<BridleLeg>& legs, const Vec3& q, int sweeps) {
  Vec3 x = q;
  std::vector<Vec3> correction(legs.size(), Vec3::Zero());
  for (int s = 0; s < sweeps; ++s) {
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const Vec3 y = x + correction[i];
      const Vec3 d = y - legs[i].anchor_m;
      const Vec3 projected = d.norm() <= legs[i].length_m ? y : Vec3(legs[i].anchor_m + legs[i].length_m * d.normalized());
      correction[i] = y - projected;
      x = projected;
    }
  }
  return x;
}

// Three legs of length l from anchors on a circle of radius r about the z axis, 120 deg apart.
std::vector<BridleLeg> symmetric(double r, double l) {
  std::vector<BridleLeg> legs;
  for (int k = 0; k < 3; ++k) {
    const double t = 2.0 * kPi * k / 3.0;
    legs.push_back({Vec3(r * std::cos(t), r * std::sin(t), 0.0), l});
  }
  return legs;
}

}  // namespace

TEST_CASE("bridle: the confluence is the projection on the legs' reach (against Dykstra's algorithm)") {
  std::uint64_t state = 20261222;
  int compared = 0, inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(splitMix64Next(state) % kMaxBridleLegs);
    std::vector<BridleLeg> legs;
    for (int i = 0; i < n; ++i) {
      legs.push_back({Vec3(uniform(state, -0.5, 0.5), uniform(state, -0.5, 0.5), uniform(state, -0.3, 0.3)),
                      uniform(state, 1.0, 2.0)});
    }
    const Vec3 q(uniform(state, -8, 8), uniform(state, -8, 8), uniform(state, -8, 8));
    const std::optional<Vec3> c = Bridle(legs).confluence(q);
    // Anchors in a box of diameter 1.54 m, so within 0.94 m of one point (Jung's theorem: D sqrt(3/8)),
    // and legs of at least 1 m: the balls always share a point.
    REQUIRE(c.has_value());
    if ((*c - q).norm() == 0) ++inside;
    // Dykstra converges linearly; 20000 sweeps take it to round-off on these well-separated sets
    // (10000 give the same figures to 1e-9 m), so 1e-7 m is its error, not the bridle's.
    const Vec3 reference = dykstra(legs, q, 20000);
    CHECK((*c - reference).norm() < 1e-7);
    for (const BridleLeg& l : legs) CHECK((*c - l.anchor_m).norm() <= l.length_m * (1 + 1e-9));
    ++compared;
  }
  CHECK(compared == 400);
  CHECK(inside < 40);  // the far ends are mostly beyond reach: the constructions are what is tested
}

TEST_CASE("bridle: a symmetric three-leg bridle pulled along its axis") {
  const double r = 0.6, l = 1.0;
  const Bridle bridle(symmetric(r, l));
  // The confluence at the apex of the pyramid, sqrt(l^2 - r^2) from the anchors' plane.
  const std::optional<Vec3> c = bridle.confluence(Vec3(0, 0, -30));
  REQUIRE(c.has_value());
  const double h = std::sqrt(l * l - r * r);
  CHECK(c->x() == doctest::Approx(0).epsilon(1e-12));
  CHECK(std::abs(c->y()) < 1e-12);
  CHECK(c->z() == doctest::Approx(-h).epsilon(1e-12));
  // Each leg carries T / (3 cos theta), cos theta = h / l.
  const double pull = 9000.0;
  const auto t = bridle.legTensions(*c, Vec3(0, 0, -pull));
  for (int k = 0; k < 3; ++k) CHECK(t[static_cast<std::size_t>(k)] == doctest::Approx(pull * l / (3 * h)).epsilon(1e-12));
  for (std::size_t k = 3; k < kMaxBridleLegs; ++k) CHECK(t[k] == 0);
}

TEST_CASE("bridle: the legs balance the pull, and their moment is the pull's at the confluence") {
  const Bridle bridle(symmetric(0.6, 1.0));
  const Vec3 about(0.3, -2.0, 1.5);  // any point: a CG
  std::uint64_t state = 7;
  int slack_cases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Far ends all around, below the anchors' plane (a pull above it folds the legs: no balance).
    const Vec3 q(uniform(state, -20, 20), uniform(state, -20, 20), uniform(state, -30, -2));
    const Vec3 c = *bridle.confluence(q);
    const Vec3 pull = 5000.0 * (q - c).normalized();
    const auto t = bridle.legTensions(c, pull);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    int slack = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(t[k] >= 0);
      slack += t[k] == 0;
      // Leg k pulls its anchor toward the confluence.
      const Vec3 anchor = bridle.legs()[k].anchor_m;
      const Vec3 f = t[k] * (c - anchor).normalized();
      force += f;
      moment += (anchor - about).cross(f);
    }
    slack_cases += slack > 0;
    // Relative to the 5000 N pull: round-off of a 3 x 3 solve.
    CHECK((force - pull).norm() < 1e-8 * 5000.0);
    CHECK((moment - (c - about).cross(pull)).norm() < 1e-8 * 5000.0 * 3.0);
  }
  CHECK(slack_cases > 20);  // pulls off to the side: a leg goes slack and the confluence swings
}

TEST_CASE("bridle: a pull off to one side is held by the legs on the other side") {
  const double r = 0.6, l = 1.0;
  const Bridle bridle(symmetric(r, l));
  // Far out along -x: leg 0 (its anchor at +x) holds alone, a pendant on its sphere.
  const Vec3 west(-40, 0, -5);
  const Vec3 c0 = *bridle.confluence(west);
  const Vec3 anchor0 = bridle.legs()[0].anchor_m;
  CHECK((c0 - (anchor0 + l * (west - anchor0).normalized())).norm() < 1e-12);
  const auto t0 = bridle.legTensions(c0, 1000.0 * (west - c0).normalized());
  CHECK(t0[0] == doctest::Approx(1000.0).epsilon(1e-12));
  CHECK(t0[1] == 0);
  CHECK(t0[2] == 0);
  // Far out along +x: legs 1 and 2 hold, the confluence on their circle, leg 0 slack.
  const Vec3 east(40, 0, -5);
  const Vec3 c = *bridle.confluence(east);
  CHECK((c - bridle.legs()[1].anchor_m).norm() == doctest::Approx(l).epsilon(1e-12));
  CHECK((c - bridle.legs()[2].anchor_m).norm() == doctest::Approx(l).epsilon(1e-12));
  CHECK((c - anchor0).norm() < l * (1 - 1e-3));
  const auto t = bridle.legTensions(c, 1000.0 * (east - c).normalized());
  CHECK(t[0] == 0);
  CHECK(t[1] > 0);
  CHECK(t[1] == doctest::Approx(t[2]).epsilon(1e-9));  // mirror symmetry about y = 0
}

TEST_CASE("bridle: a far end within reach is its own confluence; legs that do not meet have none") {
  const Bridle bridle(symmetric(0.6, 1.0));
  CHECK(*bridle.confluence(Vec3(0.1, 0.1, -0.2)) == Vec3(0.1, 0.1, -0.2));
  // Anchors 3 m apart on legs of 1 m: no point within reach of both.
  const Bridle apart({{Vec3(0, 0, 0), 1.0}, {Vec3(3, 0, 0), 1.0}});
  CHECK_FALSE(apart.confluence(Vec3(1.5, 0, -5)).has_value());
  // One leg: a pendant, its confluence on its sphere toward the far end.
  const Bridle one({{Vec3(1, 2, 3), 2.0}});
  CHECK((*one.confluence(Vec3(1, 2, -7)) - Vec3(1, 2, 1)).norm() < 1e-15);
}
