// The time series' column table (sim/timeseries_columns.h): one entry per column gives the header
// and the value, so a row always has as many cells as the header has names, and every name carries
// its unit.
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

class TableSink : public TimeseriesSink {
 public:
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  void columns(const std::vector<std::string>& n) override { names = n; }
  void row(const std::vector<double>& values, std::string_view) override { rows.push_back(values); }
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

TEST_CASE("time series: header and rows from one table, unique names, a unit on every dimensional column") {
  const Model model = buildModel(test::shippedScene("nominal.xml"));
  TableSink sink;
  RunOptions options;
  options.sink = &sink;
  const CaseResult result = Simulation(model, options).run();
  REQUIRE(result.outcome == Outcome::kCompleted);
  REQUIRE(!sink.rows.empty());

  const std::set<std::string> unique(sink.names.begin(), sink.names.end());
  CHECK(unique.size() == sink.names.size());
  for (const auto& row : sink.rows) REQUIRE(row.size() == sink.names.size());

  // Units the project writes in column names (docs/command-line.md); dimensionless columns by name.
  const std::vector<std::string> units = {"_s", "_m", "_mps", "_Pa", "_deg", "_dps", "_J", "_pct", "_N", "_m2"};
  const std::set<std::string> dimensionless = {"mach", "quat_w", "quat_x", "quat_y", "quat_z", "nav_window_open"};  // a flag, 0 or 1
  for (const std::string& name : sink.names) {
    CAPTURE(name);
    bool has_unit = false;
    for (const std::string& u : units) has_unit = has_unit || endsWith(name, u);
    CHECK((has_unit || dimensionless.count(name) == 1));
  }

  // Per canopy, tension then drag area, in scene order, every canopy of the scene.
  int canopies = 0;
  for (const ParachuteSpec& p : model.scene.parachutes) canopies += static_cast<int>(p.attach_m.size());
  int tension = 0, drag = 0;
  for (const std::string& name : sink.names) {
    tension += name.rfind("T_", 0) == 0 && endsWith(name, "_N");
    drag += name.rfind("CdS_", 0) == 0 && endsWith(name, "_m2");
  }
  CHECK(tension == canopies);
  CHECK(drag == canopies);
  CHECK(sink.names.front() == "t_s");

  // The time column steps by record_every physics steps from zero.
  const double dt = model.scene.integration.step_s * model.scene.integration.record_every;
  CHECK(sink.rows[0][0] == 0.0);
  CHECK(sink.rows[1][0] == doctest::Approx(dt).epsilon(1e-12));
  CHECK(sink.rows.back()[0] <= result.end_time_s);
}
