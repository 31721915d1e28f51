// Opening loads, weightless entrained air and telemetry timing (issue 12), each against a closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "descent_closed_form.h"
#include "scene_fixture.h"
#include "sim/simulation.h"
#include "sim/timeseries_sink.h"

using namespace chutesim;

namespace {

const RiserPeak& peakOf(const CaseResult& r, const std::string& riser) {
  for (const RiserPeak& p : r.peak_tension) {
    if (p.name == riser) return p;
  }
  throw std::invalid_argument("no riser " + riser);
}

// A sink that keeps every row by column name.
struct RowsSink : TimeseriesSink {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(const std::vector<double>& v, std::string_view) override { rows.push_back(v); }
  int column(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    throw std::invalid_argument("no column " + name);
  }
};

// A straight run of `s` with every row recorded.
CaseResult flyRecording(const ScenarioSpec& s, RowsSink& sink) {
  const Model model = buildModel(s);
  RunOptions options;
  options.sink = &sink;
  return Simulation(model, options).run();
}

}  // namespace

TEST_CASE("opening loads: at infinite mass every stage pulls its opening-load factor Cx q CdS") {
  // Infinite mass: a capsule of 1e12 kg flying level at 100 m/s without gravity, so speed and
  // density stay what they were at line stretch for every stage of the drogue and the mains.
  ScenarioSpec s = test::quiet(test::shippedScene("drogue_failure.xml"));
  s.gravity_mps2 = 0.0;
  s.vehicle.mass_kg = 1e12;
  s.vehicle.inertia_kgm2 *= 1e12 / 9300.0;
  s.initial.altitude_m = 2000.0;  // below the mortar and window altitudes: deploys at once
  s.initial.speed_mps = 100.0;
  s.initial.flight_path_rad = 0.0;
  s.sequence.window.open_min_time_s = 25.0;  // the drogue's three stages first
  // A near-rigid tether, as in a wind tunnel's load cell: Cx is defined at infinite mass on a rigid
  // riser. The shipped risers stretch 8-150 m under these loads and soak up part of the overshoot
  // (the finite-stiffness reduction that the shipped scenes show, docs/model.md's load table).
  for (ParachuteSpec& p : s.parachutes) {
    p.riser.stiffness_Npm *= 100.0;
    p.riser.damping_Nspm *= 30.0;  // damping ratio 2.5: the pack is caught without a rebound
  }
  s.sequence.run_after_release_s = 22.0;     // then the mains' three
  const Model model = buildModel(s);
  const CaseResult r = Simulation(model, RunOptions{}).run();
  REQUIRE(r.outcome == Outcome::kCompleted);
  REQUIRE(r.main_inflation_reached);
  const double q = 0.5 * model.atmosphere.at(2000.0).density_kgpm3 * 100.0 * 100.0;
  double pilot_cds = 0;
  for (const ParachuteSpec& p : s.parachutes) {
    if (p.kind == ParachuteKind::kMainPilot) pilot_cds = p.stages.back().drag_area_m2;
  }
  int checked = 0;
  for (const ParachuteSpec& p : s.parachutes) {
    if (p.kind == ParachuteKind::kMainPilot) continue;  // a pilot opens before its bridle pulls
    const RiserPeak& peak = peakOf(r, p.name + "_1");
    REQUIRE(peak.stages.size() == p.stages.size());
    for (size_t k = 0; k < p.stages.size(); ++k) {
      // The main's pilot rides on the main's canopy and pulls it on: its drag adds to the riser.
      const double extra = p.kind == ParachuteKind::kMain ? q * pilot_cds : 0.0;
      const double cx = (peak.stages[k].tension_N - extra) / (q * p.stages[k].drag_area_m2);
      MESSAGE(p.name << " stage " << k + 1 << ": Cx " << cx << " (stated " << p.stages[k].opening_load_factor
                     << "), snatch " << peak.snatch.tension_N << " N");
      // 5 %: the bound; what remains is the tether's own spring-damper response to the
      // rising drag (a fill of 0.4-2.5 s against a tether period of 0.02-0.2 s).
      CHECK(cx == doctest::Approx(p.stages[k].opening_load_factor).epsilon(0.05));
      CHECK(peak.stages[k].qbar_Pa == doctest::Approx(q).epsilon(1e-3));
      ++checked;
    }
    // The snatch is told apart from the opening and comes first.
    CHECK(peak.snatch.tension_N > 0);
    CHECK(peak.snatch.time_s < peak.stages[0].time_s);
  }
  CHECK(checked == 6);
}

TEST_CASE("descent on the mains: m g = q sum(CdS), the entrained air weightless") {
  // The nominal scene flown 60 s past release: the three mains are full open from about 16 s on.
  ScenarioSpec s = test::quiet(test::shippedScene("nominal.xml"));
  s.sequence.run_after_release_s = 60.0;
  const Model model = buildModel(s);
  Simulation sim(model, RunOptions{});
  const test::MainsCluster cluster = test::mainsCluster(s);
  const double mass = cluster.weight_mass_kg, cds = cluster.drag_area_m2;
  double sum_sim = 0, sum_analytic = 0;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    const CaseResult& r = sim.result();
    if (r.release_time_s < 0 || sim.time() < r.release_time_s + 40.0) continue;
    const CapsuleSample& c = sim.sample();
    // The capsule's own drag at its attitude, as in the drogue's terminal-velocity test.
    const double capsule_cds = test::capsuleDragArea_m2(model, c);
    sum_analytic += std::sqrt(2.0 * mass * s.gravity_mps2 / (c.density_kgpm3 * (cds + capsule_cds)));
    sum_sim += -c.velocity_mps.z();
    ++n;
  }
  REQUIRE(n > 4000);
  const double ratio = sum_sim / sum_analytic;
  MESSAGE("descent " << sum_sim / n << " m/s, analytic " << sum_analytic / n << " m/s");
  // 2 %: the bound. Left out of the closed form: the canopies' swing about the vertical
  // (their drag is along their own relative wind) and the slow deceleration as the air thickens
  // (V/(2H) dV: 0.03 % at 8 m/s).
  CHECK(ratio == doctest::Approx(1.0).epsilon(0.02));
}

TEST_CASE("telemetry: navigation columns are the frame's own, and empty before the first frame") {
  ScenarioSpec s = test::quiet(test::shippedScene("drogue_failure.xml"));
  s.navigation.mode = NavMode::kPerfect;
  s.release.strategy = "modified";
  RowsSink sink;
  const CaseResult result = flyRecording(s, sink);
  REQUIRE(result.release_command_time_s > 0);
  const int t = sink.column("t_s"), alpha = sink.column("alpha_deg"), nav = sink.column("nav_alpha_deg");
  const int rss = sink.column("sdr_rss_pct"), pitch = sink.column("sdr_pitch_pct"), tgo = sink.column("sdr_t_go_s");
  const double frame_s = 1.0 / s.release.rate_hz;
  int frames = 0, before = 0;
  bool seen = false;
  for (const std::vector<double>& row : sink.rows) {
    const auto at = [&row](int column) { return row[static_cast<size_t>(column)]; };
    if (std::isnan(at(nav))) {
      CHECK_FALSE(seen);  // empty only before the first frame
      CHECK(std::isnan(at(rss)));
      ++before;
      continue;
    }
    seen = true;
    // The modified baseline computes no prediction: that column stays empty.
    CHECK(std::isnan(at(tgo)));
    // Until the trackers have seen a peak and a trough, the percentages are empty, never -1 or -200.
    CHECK(at(rss) != -1.0);
    CHECK(at(pitch) != -200.0);
    // A row at a frame time up to the release command (after it the flight software is done):
    // perfect navigation is the truth of that very row.
    const double ticks = at(t) / frame_s;
    if (std::abs(ticks - std::round(ticks)) < 1e-9 && at(t) <= result.release_command_time_s) {
      CHECK(at(nav) == doctest::Approx(at(alpha)).epsilon(1e-12));
      ++frames;
    }
  }
  CHECK(before > 0);
  CHECK(frames > 100);
}

TEST_CASE("telemetry: the robust strategy's scores and time to go, from the window's first frame to the command") {
  ScenarioSpec s = test::quiet(test::shippedScene("drogue_failure.xml"));
  s.release.strategy = "robust";
  RowsSink sink;
  const CaseResult result = flyRecording(s, sink);
  REQUIRE(result.window_open_time_s > 0);
  REQUIRE(result.release_command_time_s >= result.window_open_time_s);
  const int t = sink.column("t_s"), now = sink.column("sdr_score_now_deg"), best = sink.column("sdr_score_best_deg");
  const int tgo = sink.column("sdr_t_go_s"), energy = sink.column("sdr_energy_now_J");
  int scored = 0;
  for (const std::vector<double>& row : sink.rows) {
    const auto at = [&row](int column) { return row[static_cast<size_t>(column)]; };
    CHECK(std::isnan(at(energy)));  // no energies: robust scores outcomes
    if (at(t) < result.window_open_time_s) {
      CHECK(std::isnan(at(now)));  // no search before the window
      continue;
    }
    REQUIRE_FALSE(std::isnan(at(now)));
    // The best candidate is never worse than now, a total angle lies in [0, 180] deg, and the time
    // to go is inside the window.
    CHECK(at(best) >= at(now));
    CHECK(at(now) >= 0.0);
    CHECK(at(best) <= 180.0);
    CHECK(at(tgo) >= 0.0);
    CHECK(at(tgo) <= s.sequence.window.length_s);
    ++scored;
  }
  CHECK(scored > 0);
  // The command is the frame whose best candidate is now (or the window's last frame).
  CHECK(result.release_reason == std::string("best_outcome_now"));
}
