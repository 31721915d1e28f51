// The flight software in the loop: every strategy releases inside the window, and the release a
// strategy chose gives exactly what an imposed release at the same time gives (the oracle's premise).
#include <doctest/doctest.h>

#include <algorithm>

#include "scene_fixture.h"
#include "sim/oracle.h"
#include "sim/simulation.h"

using namespace chutesim;

TEST_CASE("end to end: every strategy releases inside the window of the drogue-failure scene") {
  for (const std::string strategy : {"time", "baseline", "modified", "predictor"}) {
    CAPTURE(strategy);
    ScenarioSpec scene = test::shippedScene("drogue_failure.xml");
    scene.release.strategy = strategy;
    const Model model = buildModel(scene);
    const CaseResult r = Simulation(model, RunOptions{}).run();
    REQUIRE(r.outcome == Outcome::kCompleted);
    MESSAGE(strategy << ": command at +" << r.release_command_time_s - r.window_open_time_s << " s ("
                     << r.release_reason << "), min total AoA " << r.min_alpha_total_deg << " deg");
    CHECK(r.release_command_time_s >= r.window_open_time_s);
    CHECK(r.release_command_time_s <= r.window_open_time_s + scene.sequence.window.length_s);
    CHECK(r.sdr_frames > 0);
    CHECK(r.sdr_invalid_frames == 0);
    if (strategy == "time") CHECK(r.release_command_time_s == r.window_open_time_s);

    // The same release imposed at the same time: bit-identical outcome (same ride, same cut).
    RunOptions imposed;
    imposed.release_offset_s = r.release_command_time_s - r.window_open_time_s;
    const CaseResult again = Simulation(model, imposed).run();
    CHECK(again.release_command_time_s == r.release_command_time_s);
    CHECK(again.min_alpha_total_deg == r.min_alpha_total_deg);
  }
}

TEST_CASE("oracle: tries the window on its grid and keeps the best minimum total AoA") {
  const Model model = buildModel(test::shippedScene("drogue_failure.xml"));
  const OracleResult o = runOracle(model, 1, 0.5);  // a coarse grid keeps the test short
  REQUIRE(o.trials.size() == 10);                   // 0, 0.5, ..., 4.5 s of a 5 s window
  REQUIRE(o.best >= 0);
  for (const OracleTrial& t : o.trials) CHECK(t.min_alpha_total_deg <= o.best_min_alpha_total_deg);
  CHECK(o.trials[static_cast<size_t>(o.best)].min_alpha_total_deg == o.best_min_alpha_total_deg);
  // Trials are one grid step apart in command time.
  for (size_t i = 1; i < o.trials.size(); ++i) {
    CHECK(o.trials[i].release_command_time_s - o.trials[i - 1].release_command_time_s == doctest::Approx(0.5).epsilon(1e-9));
  }
  // A trial is a branch of the shared ride flown to main inflation: its minimum total AoA is the
  // straight full run's, bit for bit.
  for (const size_t k : {size_t{0}, size_t{3}, size_t{9}}) {
    CAPTURE(k);
    RunOptions imposed;
    imposed.seed = 1;
    imposed.release_offset_s = o.trials[k].offset_s;
    const CaseResult full = Simulation(model, imposed).run();
    CHECK(full.min_alpha_total_deg == o.trials[k].min_alpha_total_deg);
    CHECK(full.release_command_time_s == o.trials[k].release_command_time_s);
  }
}
