// Riser lines in the physics world (issue 7): at the real mass ratio and step (a 9,300 kg capsule, a
// 36 kg drogue pack, a 3 kg line in 40 segments, 2.5 ms) a snatch is stable and settles to the
// closed-form tension; the two riser forms agree; and a world with lines and a contact shape copies
// into one that steps on bit for bit (the shared ride of a campaign branches cases this way).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "physics/physics_world.h"

using namespace chutesim;

namespace {

constexpr double kH = 2.5e-3;

struct Snatch {
  double peak_N = 0;
  double steady_N = 0;
  bool finite = true;
};

// No gravity: a capsule at rest and a drogue pack leaving its attach point at 40 m/s, pulled by
// `pull_N` (0: a free snatch; else standing in for its drag). Once the snatch has died out the
// whole system accelerates at F / (M + m + m_line), so the riser holds M a at the capsule.
Snatch snatch(int segments, double pull_N, double* mass_total, double h = kH, double duration_s = 20.0) {
  PhysicsWorld world(0.0);
  BodyDesc cap;
  cap.mass_kg = 9300;
  cap.inertia_kgm2 = Vec3(24000, 21000, 20500).asDiagonal();
  const int capsule = world.addBody(cap);
  const Vec3 attach(3.0, 0, 0);  // on the axis through the CG, along the pull: no turning of the capsule
  BodyDesc pack;
  pack.mass_kg = 36;
  pack.inertia_kgm2 = Mat3::Identity() * 2.0;
  pack.position_m = attach;
  pack.velocity_mps = Vec3(40, 0, 0);
  const int drogue = world.addBody(pack);
  RiserParams r{30.5, 40000, 2000, 0.18};
  RiserLineParams lp;
  lp.riser = r;
  lp.segments = segments;
  lp.mass_per_length_kgpm = 0.1;
  lp.drag_width_m = 0;
  lp.stowed = true;
  const int riser = segments > 0 ? world.addRiserLine(capsule, attach, drogue, Vec3::Zero(), lp)
                                 : world.addRiser(capsule, attach, drogue, Vec3::Zero(), r);
  *mass_total = 9300 + 36 + (segments > 0 ? lp.mass_per_length_kgpm * r.length_m * (segments - 1) / segments : 0.0);
  Snatch out;
  const int steps = static_cast<int>(duration_s / h);
  for (int k = 0; k < steps; ++k) {
    if (pull_N > 0) world.applyForce(drogue, Vec3(pull_N, 0, 0));
    world.step(h);
    const double t = world.riser(riser).step_peak_N;  // the largest over the step's substeps
    out.finite = out.finite && std::isfinite(t);
    out.peak_N = std::max(out.peak_N, t);
  }
  out.steady_N = world.riser(riser).tension_N;
  return out;
}

// The massless Kelvin-Voigt riser's snatch in closed form: two bodies of reduced mass mu meeting at
// line stretch with closing speed v, x'' + 2 z w x' + w^2 x = 0, x(0) = 0, x'(0) = v (underdamped);
// the peak of T = k x + c x' while the riser is taut, sampled finely.
double closedFormSnatchPeak(double k, double c, double mu, double v) {
  const double w = std::sqrt(k / mu), z = c / (2 * std::sqrt(k * mu)), wd = w * std::sqrt(1 - z * z);
  double peak = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double t = 1e-6 * i;
    const double e = std::exp(-z * w * t);
    const double x = v / wd * e * std::sin(wd * t);
    const double xd = v * e * (std::cos(wd * t) - z * w / wd * std::sin(wd * t));
    const double tension = k * x + c * xd;
    if (tension < 0) break;
    peak = std::max(peak, tension);
  }
  return peak;
}

std::string bits(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%a %a %a", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

TEST_CASE("riser line world: a snatch at the real mass ratio and step is stable, near the closed form, and settles to M F / (M + m + m_line)") {
  double total = 0;
  // Steady: after 20 s at the riser's damping the snatch has died out (both forms settle to 1e-6).
  const Snatch two = snatch(0, 20000, &total);
  CHECK(two.steady_N == doctest::Approx(9300 * 20000 / total).epsilon(1e-6));
  const Snatch line = snatch(40, 20000, &total);
  REQUIRE(line.finite);
  CHECK(line.steady_N == doctest::Approx(9300 * 20000 / total).epsilon(1e-6));
}

TEST_CASE("riser line world: a free snatch converges with the segments and the step, below the massless closed form") {
  // The free snatch at 40 m/s (2 s: line stretch comes at 0.76 s). The massless riser's closed form
  // is the damper's c v at line stretch, 80 kN; the line's own 3 kg, set moving by the snatch and
  // stopped again, only takes from the pack's blow, so the line comes in below it. Measured: 74.7,
  // 75.2, 77.0 and 74.9 kN at 20, 40, 160 and 640 segments at 2.5 ms; 76.6 and 75.7 kN at 0.5 and
  // 0.25 ms (160 segments): all within 1.7 % of their mean, hence 3 % between any two.
  double total = 0;
  const double mu = 9300.0 * 36 / (9300 + 36);
  const double reference = closedFormSnatchPeak(40000, 2000, mu, 40);
  const Snatch coarse = snatch(40, 0, &total, kH, 2.0), fine = snatch(160, 0, &total, kH, 2.0);
  const Snatch short_step = snatch(160, 0, &total, kH / 5, 2.0);
  REQUIRE(coarse.finite);
  REQUIRE(fine.finite);
  REQUIRE(short_step.finite);
  CAPTURE(reference);
  CAPTURE(coarse.peak_N);
  CAPTURE(short_step.peak_N);
  CHECK(fine.peak_N == doctest::Approx(coarse.peak_N).epsilon(0.03));
  CHECK(fine.peak_N == doctest::Approx(short_step.peak_N).epsilon(0.03));
  CHECK(fine.peak_N < reference);
  CHECK(fine.peak_N > 0.85 * reference);
}

TEST_CASE("riser line world: a copy with lines and a contact shape steps on bit for bit") {
  PhysicsWorld world(9.80665);
  BodyDesc cap;
  cap.mass_kg = 9300;
  cap.inertia_kgm2 << 24000, 120, -80, 120, 21000, 40, -80, 40, 20500;  // products of inertia: a principal frame
  cap.position_m = Vec3(0, 0, 3000);
  cap.velocity_mps = Vec3(5, 0, -60);
  cap.omega_body_radps = Vec3(0.3, 2.0, -0.5);  // tumbling: the risers drag over the drum
  const int capsule = world.addBody(cap);
  world.addContactShape(capsule, std::make_shared<CylinderShape>(Vec3::Zero(), Vec3::UnitX(), 2.0, 1.0), Vec3(-1.1, 0, 0));
  BodyDesc pack;
  pack.mass_kg = 36;
  pack.position_m = cap.position_m + Vec3(0, 0, 1.2);
  pack.velocity_mps = cap.velocity_mps + Vec3(0, 0, 30);
  const int drogue = world.addBody(pack);
  RiserLineParams lp;
  lp.riser = RiserParams{12, 40000, 2000, 0.18};
  lp.segments = 24;
  lp.stowed = true;
  world.addRiserLine(capsule, Vec3(0, 0, 1.2), drogue, Vec3::Zero(), lp);
  world.setAir(0.9, Vec3(3, 1, 0));
  const auto run = [&](PhysicsWorld& w, int steps) {
    for (int k = 0; k < steps; ++k) {
      w.applyForce(drogue, Vec3(0, 0, 400 + 0.1 * k));
      w.step(kH);
    }
  };
  run(world, 300);
  const RiserLineState before = world.riserLine(0);
  CHECK(before.stowed_nodes < lp.segments - 1);  // paid out
  PhysicsWorld copy(world);
  run(world, 600);
  run(copy, 600);
  int touching = 0;
  for (int b = 0; b < world.bodyCount(); ++b) {
    CHECK(bits(world.body(b).position_m) == bits(copy.body(b).position_m));
    CHECK(bits(world.body(b).omega_world_radps) == bits(copy.body(b).omega_world_radps));
  }
  const RiserLineState a = world.riserLine(0), c = copy.riserLine(0);
  REQUIRE(a.points_m.size() == c.points_m.size());
  for (size_t i = 0; i < a.points_m.size(); ++i) CHECK(bits(a.points_m[i]) == bits(c.points_m[i]));
  CHECK(a.contacts.size() == c.contacts.size());
  touching = static_cast<int>(a.contacts.size());
  MESSAGE("nodes touching at the end: " << touching);
}
