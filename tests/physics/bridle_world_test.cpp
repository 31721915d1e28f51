// A bridled riser in the physics world (issue 18) against closed forms: a bob hanging under a
// symmetric three-leg bridle settles with its confluence at the pyramid's apex and its legs each
// carrying m g / (3 cos theta); while every leg stays taut the bridle is a fixed point, so a bob
// swinging on it flies as on a two-point riser from the apex; and pulled aside, the moment the
// anchor body feels is the riser's at the confluence.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "physics/physics_world.h"

using namespace chutesim;

namespace {

constexpr double kG = 9.80665;
constexpr double kRadius = 0.6, kLeg = 1.0;  // anchors on a 0.6 m circle, 1 m legs
const double kApex = std::sqrt(kLeg * kLeg - kRadius * kRadius);

std::vector<BridleLeg> legs() {
  std::vector<BridleLeg> out;
  for (int k = 0; k < 3; ++k) {
    const double t = 2.0 * kPi * k / 3.0;
    out.push_back({Vec3(kRadius * std::cos(t), kRadius * std::sin(t), 0.0), kLeg});
  }
  return out;
}

struct Hang {
  PhysicsWorld world{kG};
  int anchor = -1, bob = -1, riser = -1;
};

// A fixed anchor at 1000 m and a 100 kg bob `offset` from straight below the apex, on a riser from
// the bridle (or, bridled false, from the apex itself).
void build(Hang& h, const RiserParams& params, const Vec3& offset, bool bridled) {
  BodyDesc anchor;
  anchor.mass_kg = 0.0;
  anchor.position_m = Vec3(0, 0, 1000);
  h.anchor = h.world.addBody(anchor);
  BodyDesc bob;
  bob.mass_kg = 100.0;
  bob.inertia_kgm2 = Mat3::Identity() * 10.0;
  bob.position_m = Vec3(0, 0, 1000 - kApex - params.length_m) + offset;
  h.bob = h.world.addBody(bob);
  h.riser = h.world.addRiser(h.anchor, bridled ? Vec3::Zero() : Vec3(0, 0, -kApex), h.bob, Vec3::Zero(), params);
  if (bridled) h.world.setBridle(h.riser, legs());
}

}  // namespace

TEST_CASE("bridle in the world: the hanging bob's legs each carry m g / (3 cos theta)") {
  const RiserParams params{25.0, 40000.0, 2000.0};  // damping ratio 0.5 for 100 kg
  Hang h;
  build(h, params, Vec3::Zero(), true);
  for (int i = 0; i < 5000; ++i) h.world.step(0.001);
  const RiserState s = h.world.riser(h.riser);
  const double weight = 100.0 * kG;
  // As the two-point riser's static stretch (riser_test.cpp): 25 time constants, exact equilibrium.
  CHECK(s.tension_N == doctest::Approx(weight).epsilon(1e-7));
  CHECK(s.length_m - params.length_m == doctest::Approx(weight / params.stiffness_Npm).epsilon(1e-6));
  CHECK((s.end_a_m - Vec3(0, 0, 1000 - kApex)).norm() < 1e-9);
  REQUIRE(s.legs == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(s.leg_share[static_cast<std::size_t>(k)] * s.tension_N == doctest::Approx(weight * kLeg / (3 * kApex)).epsilon(1e-6));
  }
}

TEST_CASE("bridle in the world: all legs taut, the swing is a two-point riser's from the apex") {
  // A 2 m offset on a 25 m riser swings 4.6 deg, well inside the legs' cone (half-angle 36.9 deg):
  // the confluence stays at the apex, which the construction finds to round-off (1e-15 m).
  const RiserParams params{25.0, 40000.0, 500.0};
  Hang bridled, plain;
  build(bridled, params, Vec3(2.0, 0.7, 0), true);
  build(plain, params, Vec3(2.0, 0.7, 0), false);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    bridled.world.step(0.001);
    plain.world.step(0.001);
    worst = std::max(worst, (bridled.world.body(bridled.bob).position_m - plain.world.body(plain.bob).position_m).norm());
  }
  // Measured: bit for bit here; the bound allows the apex round-off to grow through 10 periods.
  CHECK(worst < 1e-9);
  CHECK(bridled.world.riser(bridled.riser).tension_N > 0);
}

TEST_CASE("bridle in the world: pulled aside, the confluence swings and the legs' moment is the riser's") {
  // A free body (not fixed) hangs the bob, held by an external force: the bridle's moment about its
  // CG must be that of the riser tension applied at the confluence. Zero gravity, the bob pulled
  // far aside by its initial stretch: one or two legs go slack.
  PhysicsWorld world(0.0);
  BodyDesc capsule;
  capsule.mass_kg = 1000.0;
  capsule.inertia_kgm2 = Mat3::Identity() * 500.0;
  capsule.position_m = Vec3(0, 0, 0);
  const int cap = world.addBody(capsule);
  BodyDesc bob;
  bob.mass_kg = 50.0;
  bob.position_m = Vec3(20.0, 3.0, -10.0);  // beyond the 20 m riser plus the bridle: stretched
  const int b = world.addBody(bob);
  const RiserParams params{20.0, 10000.0, 0.0};
  const int r = world.addRiser(cap, Vec3(0, 0, -0.5), b, Vec3::Zero(), params);
  std::vector<BridleLeg> bridle = legs();
  for (BridleLeg& l : bridle) l.anchor_m += Vec3(0.2, 0, -0.5);  // anchors around a point off the CG
  world.setBridle(r, bridle);
  world.step(1e-4);  // one short step: the capsule's rotation from the impulse is its moment
  const RiserState s = world.riser(r);
  REQUIRE(s.tension_N > 0);
  const Vec3 u = (s.end_b_m - s.end_a_m).normalized();
  // The confluence within reach of all legs, on the sphere of at least one (anchors where the
  // capsule now is).
  const BodyState now = world.body(cap);
  int taut = 0;
  for (const BridleLeg& l : bridle) {
    const double d = (s.end_a_m - now.pointPosition(l.anchor_m)).norm();
    CHECK(d <= l.length_m * (1 + 1e-9));
    taut += d > l.length_m * (1 - 1e-6);
  }
  CHECK(taut >= 1);
  CHECK(taut < 3);  // pulled this far aside, not every leg holds
  // The capsule's angular impulse over the step: I dw = (c x T u) h (the bodies barely move in 1e-4 s:
  // the moment arm changes by 1e-6 of itself, the tolerance's reason).
  const Vec3 dw = world.body(cap).omega_world_radps;
  const Vec3 moment = s.end_a_m.cross(s.tension_N * u);
  CHECK((500.0 * dw / 1e-4 - moment).norm() < 1e-4 * moment.norm());
}

TEST_CASE("bridle in the world: a copy of the world keeps the bridle and the break load, bit for bit") {
  // The shared ride branches a case by copying the world (physics_world.h): a bridled riser that is
  // to break must fly on, and break, in the copy as in the original.
  const RiserParams params{25.0, 40000.0, 300.0};
  Hang h;
  // Let go 45 deg out, beyond the legs' 36.9 deg cone (the confluence swings); at the low point the
  // riser pulls m g (3 - 2 cos 45 deg) = 1556 N, so a 1300 N break load (above the 981 N weight)
  // breaks it on the way down.
  const double out = 25.0 * std::sin(kPi / 4), up = 25.0 * (1 - std::cos(kPi / 4));
  build(h, params, Vec3(out, 0, up), true);
  h.world.setBreakLoad(h.riser, 1300.0);
  for (int i = 0; i < 100; ++i) h.world.step(0.001);
  REQUIRE(h.world.riserActive(h.riser));
  PhysicsWorld copy(h.world);
  bool broke = false;
  for (int i = 0; i < 4000; ++i) {
    h.world.step(0.001);
    copy.step(0.001);
    CHECK(copy.body(h.bob).position_m == h.world.body(h.bob).position_m);
    CHECK(copy.riser(h.riser).end_a_m == h.world.riser(h.riser).end_a_m);
    CHECK(copy.riserBroken(h.riser) == h.world.riserBroken(h.riser));
    broke = broke || h.world.riserBroken(h.riser);
  }
  CHECK(broke);
}
