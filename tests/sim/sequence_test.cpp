// The deployment sequence of the drogue-failure scene, end to end (paper section I).
#include <doctest/doctest.h>

#include <algorithm>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {
const Event* find(const CaseResult& r, const std::string& name, const std::string& subject = "") {
  for (const Event& e : r.events) {
    if (e.name == name && (subject.empty() || e.subject == subject)) return &e;
  }
  return nullptr;
}
int count(const CaseResult& r, const std::string& name) {
  return static_cast<int>(std::count_if(r.events.begin(), r.events.end(), [&](const Event& e) { return e.name == name; }));
}
}  // namespace

TEST_CASE("sequence: drogue failure releases at window open and flies the mains out") {
  const Model model = buildModel(test::shippedScene("drogue_failure.xml"));
  Simulation sim(model, RunOptions{});
  const CaseResult r = sim.run();
  REQUIRE(r.outcome == Outcome::kCompleted);

  // One drogue only: the failed one never fires.
  CHECK(find(r, "mortar_fire", "drogue_1"));
  CHECK_FALSE(find(r, "mortar_fire", "drogue_2"));
  // The flight software opens the window at 8000 ft in its own frame: to within one 25 ms frame of
  // descent below it (70 m/s x 25 ms = 1.75 m).
  CHECK(r.window_open_altitude_m <= 2438.4);
  CHECK(r.window_open_altitude_m > 2438.4 - 1.8);
  // The time strategy commands at window open; the cutters act one latency later (70 ms, exact in ticks).
  CHECK(r.release_command_time_s == r.window_open_time_s);
  CHECK(r.release_time_s - r.release_command_time_s == doctest::Approx(0.070).epsilon(1e-9));
  // Main pilots at release, then bag extraction, then line stretch of every main, then its stages.
  CHECK(count(r, "mortar_fire") == 1 + 3);
  CHECK(count(r, "bag_extraction") == 3);
  CHECK(count(r, "line_stretch") == 1 + 3);
  CHECK(count(r, "disreef") == 2 + 3 * 2);
  REQUIRE(r.bag_extraction_time_s > r.release_time_s);
  REQUIRE(r.main_inflation_start_s > r.bag_extraction_time_s);
  // Under one drogue the capsule falls faster (68 against 55 m/s) and the main lines pay out sooner
  // than in the nominal case the bridle is calibrated on (test below); with no line-stripping drag in
  // the model (docs/limitations.md) the free flight is shorter, but must stay of the paper's order.
  MESSAGE("free flight " << r.free_flight_s << " s, min total AoA " << r.min_alpha_total_deg << " deg");
  CHECK(r.free_flight_s > 2.2);
  CHECK(r.free_flight_s < 3.4);
  // The run goes on to 20 s after release.
  CHECK(r.end_time_s == doctest::Approx(r.release_time_s + 20.0).epsilon(1e-9));
  // eq. 32 minimum lies between release and main inflation, and eq. 31 is never negative.
  CHECK(r.min_alpha_total_time_s >= r.release_time_s);
  CHECK(r.min_alpha_total_time_s <= r.main_inflation_start_s);
  CHECK(r.energy_at_release_J >= 0.0);
  CHECK(r.apex_forward == (r.min_alpha_total_deg < 90.0));
  // Every riser that flew carried load; the failed drogue carried none.
  for (const RiserPeak& p : r.peak_tension) CHECK_MESSAGE((p.tension_N > 0) == (p.name != "drogue_2"), p.name);
}

TEST_CASE("sequence: about 3.1 s from release to main first-stage inflation in the nominal case") {
  const Model model = buildModel(test::shippedScene("nominal.xml"));
  const CaseResult r = Simulation(model, RunOptions{}).run();
  REQUIRE(r.main_inflation_reached);
  MESSAGE("nominal free flight " << r.free_flight_s << " s");
  // Paper section I: "about 3.1 s". The pilot bridle length is the one calibrated number; the
  // margin is the spread the attitude at release puts on the extraction (+-0.1 s across seeds).
  CHECK(r.free_flight_s == doctest::Approx(3.1).epsilon(0.2 / 3.1));
}
