// Riser checks against closed-form results: static stretch, slackness, and the spring period.
#include <doctest/doctest.h>

#include <cmath>

#include "physics/physics_world.h"

using namespace chutesim;

namespace {

struct Pendulum {
  PhysicsWorld world{9.80665};
  int anchor = -1;
  int bob = -1;
  int riser = -1;
};

// A fixed anchor and a 100 kg bob hanging on a riser straight below it.
void build(Pendulum& p, const RiserParams& params, double start_stretch_m, double mass = 100.0) {
  BodyDesc anchor;
  anchor.mass_kg = 0.0;
  anchor.position_m = Vec3(0, 0, 1000);
  p.anchor = p.world.addBody(anchor);
  BodyDesc bob;
  bob.mass_kg = mass;
  bob.inertia_kgm2 = Mat3::Identity() * 10.0;
  bob.position_m = Vec3(0, 0, 1000 - params.length_m - start_stretch_m);
  p.bob = p.world.addBody(bob);
  p.riser = p.world.addRiser(p.anchor, Vec3::Zero(), p.bob, Vec3::Zero(), params);
}

}  // namespace

TEST_CASE("riser: steady stretch and tension carry the weight (mg = k e)") {
  const RiserParams params{25.0, 40000.0, 2000.0};  // damping ratio 0.5 for 100 kg
  for (double h : {0.001, 0.005}) {
    CAPTURE(h);
    Pendulum p;
    build(p, params, 0.0);
    for (int i = 0; i < static_cast<int>(5.0 / h); ++i) p.world.step(h);
    const double weight = 100.0 * 9.80665;
    // Backward Euler has the exact static equilibrium; after 5 s (25 time constants of the damped
    // oscillator, 1/(zeta w_n) = 0.1 s) the transient is below 1e-9 of the stretch.
    CHECK(p.world.riser(p.riser).tension_N == doctest::Approx(weight).epsilon(1e-7));
    CHECK(p.world.riser(p.riser).length_m - params.length_m ==
          doctest::Approx(weight / params.stiffness_Npm).epsilon(1e-6));
    CHECK(std::abs(p.world.body(p.bob).velocity_mps.z()) < 1e-8);
  }
}

TEST_CASE("riser: slack when compressed, so bodies move freely") {
  PhysicsWorld world(0.0);
  BodyDesc a;
  a.mass_kg = 50;
  a.velocity_mps = Vec3(1, 0, 0);
  BodyDesc b = a;
  b.position_m = Vec3(5, 0, 0);
  b.velocity_mps = Vec3(-1, 0, 0);
  const int ia = world.addBody(a);
  const int ib = world.addBody(b);
  const int r = world.addRiser(ia, Vec3::Zero(), ib, Vec3::Zero(), RiserParams{10.0, 1e6, 1e3});
  for (int i = 0; i < 1000; ++i) {
    world.step(0.001);
    CHECK(world.riser(r).tension_N == 0.0);
  }
  // Exactly free motion: velocities untouched to the last bit.
  CHECK(world.body(ia).velocity_mps.x() == 1.0);
  CHECK(world.body(ib).velocity_mps.x() == -1.0);
}

TEST_CASE("riser: undamped bounce period matches 2 pi sqrt(m/k) while taut") {
  // Pull the bob down 0.1 m from its static stretch and let it oscillate; the stretch stays
  // positive (static stretch 0.245 m), so the riser acts as a linear spring of period 2 pi sqrt(m/k).
  const RiserParams params{25.0, 4000.0, 0.0};
  const double h = 0.0005;
  Pendulum p;
  const double static_stretch = 100.0 * 9.80665 / params.stiffness_Npm;
  build(p, params, static_stretch + 0.1);
  double prev = p.world.riser(p.riser).length_m;
  std::vector<double> crossings;  // upward crossings of the static length
  const double level = params.length_m + static_stretch;
  for (int i = 0; i < static_cast<int>(10.0 / h); ++i) {
    p.world.step(h);
    const double len = p.world.riser(p.riser).length_m;
    if (prev > level && len <= level) crossings.push_back((i + (prev - level) / (prev - len)) * h);
    prev = len;
  }
  REQUIRE(crossings.size() >= 5);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double expected = 2.0 * kPi * std::sqrt(100.0 / params.stiffness_Npm);
  // Symplectic/backward Euler shifts the frequency by O((w h)^2) = 4e-5 here; crossing interpolation
  // adds about h / (10 periods) = 5e-5 s. 1e-3 relative covers both with margin.
  CHECK(period == doctest::Approx(expected).epsilon(1e-3));
}

TEST_CASE("riser twist: a hanging bob twists like a multifilar pendulum, k_t = T r^2/L") {
  // Torsion pendulum: period 2 pi sqrt(I / k_t) with k_t = m g * twist_arm.
  const RiserParams params{25.0, 40000.0, 2000.0, 0.2};
  const double h = 0.001;
  // Spin the bob about the riser (vertical) axis at 0.1 rad/s: a small twist amplitude.
  Pendulum q;
  BodyDesc anchor;
  anchor.mass_kg = 0.0;
  anchor.position_m = Vec3(0, 0, 1000);
  q.anchor = q.world.addBody(anchor);
  BodyDesc bob;
  bob.mass_kg = 100.0;
  bob.inertia_kgm2 = Vec3(10.0, 10.0, 4.0).asDiagonal();  // 4 kg m^2 about the riser axis (z)
  bob.position_m = Vec3(0, 0, 1000 - params.length_m - 100.0 * 9.80665 / params.stiffness_Npm);
  bob.omega_body_radps = Vec3(0, 0, 0.1);
  q.bob = q.world.addBody(bob);
  q.riser = q.world.addRiser(q.anchor, Vec3::Zero(), q.bob, Vec3::Zero(), params);
  double prev = 0;
  std::vector<double> crossings;  // downward zero crossings of the twist rate
  for (int i = 0; i < static_cast<int>(20.0 / h); ++i) {
    q.world.step(h);
    const double rate = q.world.body(q.bob).omega_world_radps.z();
    if (i > 0 && prev > 0 && rate <= 0) crossings.push_back((i + prev / (prev - rate)) * h);
    prev = rate;
  }
  REQUIRE(crossings.size() >= 4);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double expected = 2.0 * kPi * std::sqrt(4.0 / (100.0 * 9.80665 * params.twist_arm_m));
  MESSAGE("twist period " << period << " s, expected " << expected << " s");
  // Backward Euler shifts the frequency by O((w h)^2) ~ 5e-5 and the crossing interpolation by
  // about h / cycles; 1e-3 relative covers both. The twist never exceeds the undamped amplitude
  // omega0 / w_n (backward Euler only dissipates); 1 % for the discrete peak.
  CHECK(period == doctest::Approx(expected).epsilon(1e-3));
  CHECK(std::abs(q.world.riser(q.riser).twist_rad) < 0.1 / std::sqrt(100.0 * 9.80665 * 0.2 / 4.0) * 1.01);
}
