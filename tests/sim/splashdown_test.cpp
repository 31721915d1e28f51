// Flight to the surface (<sequence end="splashdown">): the run ends on the step that crosses the
// surface, and the landing time, speeds and point are interpolated to the crossing. No check here
// depends on the descent rate's value under the mains.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

// The recorded columns the landing is compared with.
struct Row {
  double t_s, alt_m, x_m, y_m, vx_mps, vy_mps, vz_mps;
};

class RowSink : public TimeseriesSink {
 public:
  std::vector<Row> rows;
  void columns(const std::vector<std::string>& names) override {
    // The leading columns, in the order docs/command-line.md documents them.
    const std::vector<std::string> want = {"t_s", "alt_m", "x_m", "y_m", "vx_mps", "vy_mps", "vz_mps"};
    REQUIRE(names.size() >= want.size());
    for (size_t i = 0; i < want.size(); ++i) REQUIRE(names[i] == want[i]);
  }
  void row(const std::vector<double>& v, std::string_view) override { rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6]}); }
};

struct Flown {
  CaseResult result;
  CapsuleSample last;  // the truth at the end: the first sample at or below the surface
  std::vector<Row> rows;
  double h = 0;
};

Flown fly(const ScenarioSpec& scene, std::uint64_t seed = 1) {
  const Model model = buildModel(scene);
  RowSink sink;
  RunOptions options;
  options.seed = seed;
  options.sink = &sink;
  Simulation sim(model, options);
  Flown out;
  out.result = sim.run();
  out.last = sim.sample();
  out.rows = std::move(sink.rows);
  out.h = scene.integration.step_s;
  return out;
}

const Event* findEvent(const CaseResult& r, const std::string& name) {
  for (const Event& e : r.events) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

// The crossing of `surface` by the recorded altitude, linear between the two rows around it.
Row crossingOfRows(const std::vector<Row>& rows, double surface) {
  for (size_t i = 1; i < rows.size(); ++i) {
    const Row& a = rows[i - 1];
    const Row& b = rows[i];
    if (a.alt_m > surface && b.alt_m <= surface) {
      const double f = (a.alt_m - surface) / (a.alt_m - b.alt_m);
      const auto at = [f](double u, double w) { return u + f * (w - u); };
      return Row{at(a.t_s, b.t_s), surface, at(a.x_m, b.x_m), at(a.y_m, b.y_m), at(a.vx_mps, b.vx_mps), at(a.vy_mps, b.vy_mps),
                 at(a.vz_mps, b.vz_mps)};
    }
  }
  FAIL("the recorded altitude never crosses " << surface << " m");
  return rows.back();
}

// What every landing must satisfy: the end within one step of the surface, the landing between the
// last two step times, and the landing values those of the time series' last rows carried on to it.
void checkLanding(const Flown& f, double surface) {
  const CaseResult& r = f.result;
  REQUIRE(r.outcome == Outcome::kCompleted);
  REQUIRE(r.landed);
  CHECK(r.release_time_s > 0);
  CHECK(r.main_inflation_reached);
  // The final sample is the first at or below the surface: below it by less than one step's descent.
  const double vz = f.last.velocity_mps.z();
  CHECK(vz < 0);
  CHECK(f.last.altitude() <= surface);
  CHECK(f.last.altitude() >= surface - std::abs(vz) * f.h);
  // The landing lies within the last step, [end - h, end].
  CHECK(r.landing_time_s <= r.end_time_s);
  CHECK(r.landing_time_s >= r.end_time_s - f.h * (1 + 1e-9));
  const Event* landing = findEvent(r, "landing");
  REQUIRE(landing != nullptr);
  CHECK(landing->t_s == r.landing_time_s);
  CHECK(landing->altitude_m == surface);
  CHECK(r.events.back().name == "end");
  // The time series: every row above the surface (the crossing is after the last recorded row),
  // and the last row, carried on at its own velocity to the landing time (at most a record interval
  // and a step later: 12.5 ms in the shipped scenes), gives the landing values to within what the
  // acceleration over that interval can change (gusts of a few m/s^2: about 0.1 mm and 0.03 m/s).
  REQUIRE(f.rows.size() > 2);
  for (const Row& row : f.rows) REQUIRE(row.alt_m > surface);
  const Row& last = f.rows.back();
  const double dt = r.landing_time_s - last.t_s;
  CHECK(dt >= 0);
  CHECK(dt <= 5 * f.h * (1 + 1e-9));
  CHECK(std::abs(last.alt_m + last.vz_mps * dt - surface) < 0.002);
  CHECK(std::abs(last.x_m + last.vx_mps * dt - r.landing_x_m) < 0.002);
  CHECK(std::abs(last.y_m + last.vy_mps * dt - r.landing_y_m) < 0.002);
  CHECK(std::abs(-last.vz_mps - r.landing_vertical_speed_mps) < 0.05);
  CHECK(std::abs(std::hypot(last.vx_mps, last.vy_mps) - r.landing_horizontal_speed_mps) < 0.05);
  CHECK(r.landing_vertical_speed_mps > 0);  // downward is positive
}

}  // namespace

TEST_CASE("splashdown: the shipped scene flies to the sea surface and lands within the last step") {
  const ScenarioSpec scene = test::shippedScene("splashdown.xml");
  REQUIRE(scene.sequence.end == RunEnd::kSplashdown);
  REQUIRE(scene.sequence.surface_altitude_m == 0.0);
  const Flown sea = fly(scene);
  MESSAGE("landing at " << sea.result.landing_time_s << " s, " << sea.result.landing_vertical_speed_mps << " m/s down, "
                        << sea.result.landing_horizontal_speed_mps << " m/s horizontal, at (" << sea.result.landing_x_m
                        << ", " << sea.result.landing_y_m << ") m; " << sea.result.steps << " steps");
  checkLanding(sea, 0.0);
  CHECK(sea.result.diagnostic.empty());
  // Well past the 20 s run-out of end="release": the mains carried it down.
  CHECK(sea.result.landing_time_s > sea.result.release_time_s + 20.0);

  // A surface at 500 m: the same flight (same seed, same steps until then) ends at its crossing, so
  // its landing is where the first flight's time series crossed 500 m, to within the linear
  // interpolation of 10 ms rows (the curvature of the path over one row: well under a millimetre).
  ScenarioSpec high = scene;
  high.sequence.surface_altitude_m = 500.0;
  const Flown ground = fly(high);
  checkLanding(ground, 500.0);
  CHECK(ground.result.landing_time_s < sea.result.landing_time_s);
  const Row crossing = crossingOfRows(sea.rows, 500.0);
  CHECK(std::abs(ground.result.landing_time_s - crossing.t_s) < 1e-4);
  CHECK(std::abs(ground.result.landing_x_m - crossing.x_m) < 1e-3);
  CHECK(std::abs(ground.result.landing_y_m - crossing.y_m) < 1e-3);
  CHECK(std::abs(ground.result.landing_vertical_speed_mps + crossing.vz_mps) < 0.01);
  CHECK(std::abs(ground.result.landing_horizontal_speed_mps - std::hypot(crossing.vx_mps, crossing.vy_mps)) < 0.01);
}

TEST_CASE("splashdown: a max_time too short for the descent is valid input and times out, not landed") {
  // The scene file (tests/sim/data) reads and validates: a short max_time is no input error.
  const ScenarioSpec scene = readScenario(test::sourcePath("tests/sim/data/splashdown_short.xml"));
  REQUIRE(scene.sequence.end == RunEnd::kSplashdown);
  REQUIRE(scene.sequence.max_time_s == 100.0);
  const Model model = buildModel(scene);
  const CaseResult r = Simulation(model, RunOptions{}).run();
  CHECK(r.outcome == Outcome::kTimedOut);
  CHECK(r.diagnostic == "not landed by max_time 100 s");
  CHECK_FALSE(r.landed);
  CHECK(r.release_time_s > 0);  // released and under the mains, but still in the air
  CHECK(r.end_time_s == doctest::Approx(100.0));
  CHECK(findEvent(r, "landing") == nullptr);
}

TEST_CASE("splashdown: with end=release a surface above the run-out still ends the run there, landed") {
  // Released at about 2430 m, under the mains from about 2230 m, 1840 m at the end of the 20 s
  // run-out in the nominal case: a surface at 1900 m is reached before it.
  ScenarioSpec scene = test::shippedScene("nominal.xml");
  REQUIRE(scene.sequence.end == RunEnd::kRelease);
  scene.sequence.surface_altitude_m = 1900.0;
  const Flown f = fly(scene);
  checkLanding(f, 1900.0);
  CHECK(f.result.diagnostic == "reached the surface");
  CHECK(f.result.end_time_s < f.result.release_time_s + 20.0);
}
