// NESC check case Atmos_02 (NASA/TM-2015-218675, vol. I): a torque-free tumbling brick.
#include <doctest/doctest.h>

#include <cmath>

#include "physics/physics_world.h"

using namespace chutesim;

namespace {

// Brick inertia in slug ft^2 (only ratios matter torque-free) and initial body rates, from the
// check case definition: p, q, r = 10, 20, 30 deg/s.
const Mat3 kInertia = Vec3(0.001894220, 0.006211019, 0.007194665).asDiagonal();
const Vec3 kRates0 = Vec3(10.0, 20.0, 30.0) * kDegToRad;

// Independent reference: RK4 on Euler's equations for the body rates (eq. 6 with M = 0).
Vec3 eulerRk4(Vec3 w, double t_end, double h) {
  const Vec3 i = kInertia.diagonal();
  const auto f = [&](const Vec3& x) {
    return Vec3((i.y() - i.z()) * x.y() * x.z() / i.x(), (i.z() - i.x()) * x.x() * x.z() / i.y(),
                (i.x() - i.y()) * x.x() * x.y() / i.z());
  };
  for (int n = 0; n < static_cast<int>(std::lround(t_end / h)); ++n) {
    const Vec3 k1 = f(w), k2 = f(w + 0.5 * h * k1), k3 = f(w + 0.5 * h * k2), k4 = f(w + h * k3);
    w += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return w;
}

Vec3 bulletRates(double t_end, double h, double* energy_drift = nullptr) {
  PhysicsWorld world(0.0);
  BodyDesc brick;
  brick.mass_kg = 2.26;
  brick.inertia_kgm2 = kInertia;
  brick.omega_body_radps = kRates0;
  const int b = world.addBody(brick);
  const auto energy = [&] {
    const Vec3 w = world.body(b).omega_body();
    return 0.5 * w.dot(kInertia * w);
  };
  const double e0 = energy();
  for (int n = 0; n < static_cast<int>(std::lround(t_end / h)); ++n) world.step(h);
  if (energy_drift) *energy_drift = std::abs(energy() / e0 - 1.0);
  return world.body(b).omega_body();
}

}  // namespace

TEST_CASE("NESC Atmos_02 tumbling brick: rates at 30 s against the reference") {
  // The independent RK4 integration reproduces the published reference rates at 30 s
  // (12.618, -17.397, 31.120 deg/s, engine-notes.md) to their printed precision.
  const Vec3 ref = eulerRk4(kRates0, 30.0, 1e-4) * kRadToDeg;
  CHECK(ref.x() == doctest::Approx(12.618).epsilon(2e-4));
  CHECK(ref.y() == doctest::Approx(-17.397).epsilon(2e-4));
  CHECK(ref.z() == doctest::Approx(31.120).epsilon(2e-4));

  // Bullet's implicit gyroscopic integrator is first order: the error halves with the step.
  const Vec3 coarse = bulletRates(30.0, 0.002) * kRadToDeg;
  const Vec3 fine = bulletRates(30.0, 0.001) * kRadToDeg;
  const double err_coarse = (coarse - ref).norm();
  const double err_fine = (fine - ref).norm();
  MESSAGE("brick rates at 1 ms: " << fine.transpose() << " deg/s, error " << err_fine);
  // engine-notes.md measured 0.04 deg/s at 1 ms; 0.1 deg/s bounds it with margin.
  CHECK(err_fine < 0.1);
  // First-order convergence: halving the step should cut the error by about two (1.6 to 2.4).
  CHECK(err_coarse / err_fine == doctest::Approx(2.0).epsilon(0.2));
}

TEST_CASE("torque-free motion keeps its rotational energy") {
  double drift_coarse = 0, drift_fine = 0;
  bulletRates(30.0, 0.002, &drift_coarse);
  bulletRates(30.0, 0.001, &drift_fine);
  MESSAGE("energy drift over 30 s: " << drift_coarse << " at 2 ms, " << drift_fine << " at 1 ms");
  // The implicit gyroscopic step dissipates energy at first order in h; the drift at 1 ms must be
  // small and must shrink with the step (both checks fail for an unstable or wrong integrator).
  CHECK(drift_fine < 1e-3);
  CHECK(drift_fine < 0.7 * drift_coarse);
}
