#include "sim/benchmark.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "physics/physics_world.h"
#include "sim/simulation.h"

namespace chutesim {
namespace {
double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}
}  // namespace

BenchReport benchmarkScene(const Model& model, int repeats) {
  BenchReport r;
  r.wall_s = 1e300;
  std::map<int, long long> steps_with;  // body count -> steps flown with that many bodies
  for (int i = 0; i < std::max(repeats, 1); ++i) {
    steps_with.clear();
    const auto start = std::chrono::steady_clock::now();
    Simulation sim(model, RunOptions{});
    while (!sim.finished()) {
      sim.step();
      ++steps_with[sim.bodyCount()];
    }
    r.wall_s = std::min(r.wall_s, seconds(start));
    r.steps = sim.result().steps;
    r.sim_time_s = sim.result().end_time_s;
    r.bodies = sim.bodyCount();
  }
  r.us_per_step = 1e6 * r.wall_s / static_cast<double>(std::max<long long>(r.steps, 1));
  r.real_time_factor = r.sim_time_s / r.wall_s;

  // The bare world: Bullet alone stepping the same number of bodies for the same number of steps
  // as the case had them (bodies join as parachutes deploy), with no forces and no risers.
  double bare = 1e300;
  for (int i = 0; i < std::max(repeats, 1); ++i) {
    double total = 0;
    for (const auto& [count, steps] : steps_with) {
      PhysicsWorld world(model.scene.gravity_mps2);
      for (int b = 0; b < count; ++b) {
        BodyDesc d;
        d.mass_kg = b == 0 ? model.scene.vehicle.mass_kg : 50.0;
        d.inertia_kgm2 = b == 0 ? model.scene.vehicle.inertia_kgm2 : Mat3::Identity() * 10.0;
        d.position_m = Vec3(0, 10.0 * b, 3000.0);
        world.addBody(d);
      }
      const auto start = std::chrono::steady_clock::now();
      for (long long s = 0; s < steps; ++s) world.step(model.scene.integration.step_s);
      total += seconds(start);
    }
    bare = std::min(bare, total);
  }
  r.bare_us_per_step = 1e6 * bare / static_cast<double>(std::max<long long>(r.steps, 1));
  r.ratio_to_bare = r.us_per_step / r.bare_us_per_step;
  return r;
}

}  // namespace chutesim
