// A Mach-dependent damping table flown (issue 18): the shipped Cmq written at two Machs flies the
// shipped flight bit for bit; raising it at the high Mach changes the flight.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "numeric_csv.h"
#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

// The shipped damping table as (alpha_total_deg, mach, Cmq) rows at Mach 0.1 and 0.9, the second
// scaled by `high_factor`.
std::string byMach(double high_factor, const std::string& name) {
  const test::NumericCsv shipped = test::readNumericCsv(test::sourcePath("assets/aero/damping.csv"));
  test::NumericCsv out{"alpha_total_deg,mach,Cmq", {}};
  for (const std::vector<double>& row : shipped.rows) {
    out.rows.push_back({row[0], 0.1, row[1]});
    out.rows.push_back({row[0], 0.9, row[1] * high_factor});
  }
  return test::writeTempFile(name, test::numericCsvText(out));
}

CaseResult fly(const ScenarioSpec& s) { return Simulation(buildModel(s), RunOptions{}).run(); }

}  // namespace

TEST_CASE("Mach-dependent Cmq in flight: the same values at every Mach fly the shipped flight bit for bit") {
  const ScenarioSpec shipped = test::quiet(test::shippedScene("drogue_failure.xml"));
  ScenarioSpec same = shipped;
  same.vehicle.aero.damping_table = byMach(1.0, "chutesim_cmq_same_by_mach.csv");
  const CaseResult a = fly(shipped), b = fly(same);
  CHECK(a.release_time_s == b.release_time_s);
  CHECK(a.min_alpha_total_deg == b.min_alpha_total_deg);
  CHECK(a.energy_at_release_J == b.energy_at_release_J);

  // Three times the damping at Mach 0.9: the drogue ride, at Mach 0.2-0.5, moves; it would not if the
  // Mach column were ignored.
  ScenarioSpec stronger = shipped;
  stronger.vehicle.aero.damping_table = byMach(3.0, "chutesim_cmq_strong_by_mach.csv");
  const CaseResult c = fly(stronger);
  CHECK(c.outcome == Outcome::kCompleted);
  CHECK(c.energy_at_release_J != a.energy_at_release_J);
}
