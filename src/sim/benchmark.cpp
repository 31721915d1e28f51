#include "sim/benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "physics/block_tridiagonal.h"
#include "physics/physics_world.h"
#include "sim/flight_software.h"
#include "sim/simulation.h"

namespace chutesim {
namespace {
double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}
}  // namespace

BenchReport benchmarkScene(const Model& model, int repeats, bool stages) {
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
    r.lines = sim.lineWork();
  }
  r.us_per_step = 1e6 * r.wall_s / static_cast<double>(std::max<long long>(r.steps, 1));
  r.real_time_factor = r.sim_time_s / r.wall_s;

  // The breakdown: one more flight, its stages timed.
  if (stages) {
    RunOptions options;
    options.profile = &r.profile;
    const auto start = std::chrono::steady_clock::now();
    Simulation(model, options).run();
    r.profiled_us_per_step = 1e6 * seconds(start) / static_cast<double>(std::max<long long>(r.profile.steps, 1));
    r.lap_cost_s = stepLapCost_s();
  }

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

double benchmarkBlockSolve_ns_per_row(int rows) {
  // A taut line's blocks: segment j pulls along n_j (turning a little from one to the next) with
  // the axial and geometric stiffness of a drogue riser in 40 segments at 2.5 ms (h K = h (k + c/h)
  // n n^T + h (T / l)(I - n n^T)); nodes of 0.2 kg. The values only keep the system as conditioned
  // as a line's: the elimination's work does not depend on them.
  const double h = 2.5e-3, node_kg = 0.2, axial = h * (4e6 + 4e3 / h), geometric = h * 2e4;
  std::vector<Mat3> block(static_cast<size_t>(rows));
  for (size_t j = 0; j < block.size(); ++j) {
    const double turn = 0.01 * static_cast<double>(j);
    const Vec3 n(std::cos(turn), std::sin(turn), 0.1);
    const Vec3 u = n.normalized();
    block[j] = axial * u * u.transpose() + geometric * (Mat3::Identity() - u * u.transpose());
  }
  BlockTridiagonal system;
  system.resize(rows);
  for (int i = 0; i < rows; ++i) {
    const size_t ii = static_cast<size_t>(i);
    const Mat3 below = i > 0 ? block[ii - 1] : Mat3::Zero();
    const Mat3 above = i + 1 < rows ? block[ii] : Mat3::Zero();
    system.diag(i) = node_kg * Mat3::Identity() + h * (below + above);
    system.lower(i) = -h * below;
    system.upper(i) = -h * above;
    system.rhs(i) = Vec3(1.0, 0.5 * i, -9.81 * h);
  }
  std::vector<Vec3> x;
  double best = 1e300;
  double sink = 0;  // read, so the solves are not optimised away
  for (int round = 0; round < 3; ++round) {
    long long solves = 0;
    const auto start = std::chrono::steady_clock::now();
    double wall = 0;
    while (wall < 0.1) {
      for (int k = 0; k < 100; ++k) {
        system.solve(x);
        sink += x.back().x();
      }
      solves += 100;
      wall = seconds(start);
    }
    best = std::min(best, 1e9 * wall / static_cast<double>(solves * rows));
  }
  return std::isfinite(sink) ? best : 0.0;
}

namespace {
// Keeps the recorded rows of the columns it is asked for.
class CaptureSink : public TimeseriesSink {
 public:
  explicit CaptureSink(std::vector<std::string> wanted) : m_wanted(std::move(wanted)) {}
  void columns(const std::vector<std::string>& names) override {
    for (const std::string& w : m_wanted) {
      m_index.push_back(static_cast<int>(std::find(names.begin(), names.end(), w) - names.begin()));
    }
  }
  void row(const std::vector<double>& values, std::string_view) override {
    std::vector<double> r;
    for (int i : m_index) r.push_back(values[static_cast<size_t>(i)]);
    rows.push_back(std::move(r));
  }
  std::vector<std::vector<double>> rows;

 private:
  std::vector<std::string> m_wanted;
  std::vector<int> m_index;
};
}  // namespace

StrategyCallBench benchmarkStrategyCalls(const Model& model, const std::string& strategy) {
  StrategyCallBench b;
  CaptureSink sink({"t_s", "nav_alpha_deg", "nav_beta_deg", "p_dps", "q_dps", "r_dps", "nav_qbar_Pa", "speed_mps"});
  RunOptions options;
  options.sink = &sink;
  options.release_offset_s = model.scene.sequence.window.length_s;  // ride the whole window
  const CaseResult r = Simulation(model, options).run();
  const std::unique_ptr<sdr::Strategy> predictor = makeStrategy(model, strategy);
  if (!predictor) return b;
  const bool is_predictor = strategy == "predictor";
  sdr::PredictorParams fast, paper;
  if (is_predictor) {
    fast = predictorParams(model);
    paper = fast;
    paper.march_step_s = paper.step_s;
  }
  b.period_s = 1.0 / model.scene.release.rate_hz;
  const double open = r.window_open_time_s, length = model.scene.sequence.window.length_s;
  std::vector<double> all, at_start, per_step_ns;
  for (const std::vector<double>& row : sink.rows) {
    if (row[0] < open || row[0] >= open + length) continue;
    sdr::NavState nav;
    nav.t_s = row[0];
    nav.alpha_rad = row[1] * kDegToRad;
    nav.beta_rad = row[2] * kDegToRad;
    nav.p_radps = row[3] * kDegToRad;
    nav.q_radps = row[4] * kDegToRad;
    nav.r_radps = row[5] * kDegToRad;
    nav.qbar_Pa = row[6];
    nav.vinf_mps = row[7];
    nav.window.open = true;
    nav.window.time_since_open_s = row[0] - open;
    nav.window.time_to_close_s = open + length - row[0];
    // Best of three identical calls, each from the strategy's state before this frame (a copy made
    // outside the timing): the cost of the computation, without the odd interruption of the
    // operating system. Then the frame is flown once more for real, so the next frame starts from
    // the state a flight would have (the robust strategy's memory orders its search).
    double us = 1e300;
    int steps = 0;
    for (int rep = 0; rep < 3; ++rep) {
      const std::unique_ptr<sdr::Strategy> copy = predictor->clone();
      const auto start = std::chrono::steady_clock::now();
      const sdr::Decision d = copy->step(nav);
      us = std::min(us, 1e6 * seconds(start));
      steps = d.telemetry.predictor_steps;
    }
    (void)predictor->step(nav);
    if (is_predictor) {
      const sdr::RotState start{nav.alpha_rad, nav.beta_rad, nav.p_radps, nav.q_radps, nav.r_radps};
      const double left = nav.window.time_to_close_s;
      const double a = sdr::predict(fast, start, nav.qbar_Pa, nav.vinf_mps, left).t_go_s;
      const double e = sdr::predict(paper, start, nav.qbar_Pa, nav.vinf_mps, left).t_go_s;
      const int diff = static_cast<int>(std::lround(std::abs(a - e) / fast.step_s));
      b.tgo_equal += diff == 0 ? 1 : 0;
      b.tgo_max_diff_steps = std::max(b.tgo_max_diff_steps, diff);
      b.release_differs += (a == 0.0) != (e == 0.0) ? 1 : 0;
    }
    if (all.empty() || us > *std::max_element(all.begin(), all.end())) b.worst_steps = steps;
    b.max_steps = std::max(b.max_steps, steps);
    if (steps > 0) per_step_ns.push_back(1e3 * us / steps);
    all.push_back(us);
    if (nav.window.time_since_open_s < 0.1) at_start.push_back(us);
  }
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  b.calls = static_cast<int>(all.size());
  b.start_us = median(at_start);
  b.median_us = median(all);
  b.worst_us = all.empty() ? 0.0 : *std::max_element(all.begin(), all.end());
  b.frame_fraction = b.worst_us * 1e-6 / b.period_s;
  b.ns_per_step = median(per_step_ns);
  return b;
}

}  // namespace chutesim
