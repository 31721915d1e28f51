// The drogue snatch of the shipped nominal scene with the drogue risers as lines of segments (issue
// 12): it converges with the segment count, and lies below the two-point riser's, which has no line
// to lay out and pull straight.
#include <doctest/doctest.h>

#include <string>

#include "scene_fixture.h"
#include "test_budget.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

// The drogue_1 snatch peak (N) of the nominal scene's first 2 s (line stretch comes at 1.15 s),
// with the drogue risers as lines of `segments` (0: the shipped two-point risers).
double drogueSnatch(int segments) {
  ScenarioSpec spec = test::shippedScene("nominal.xml");
  spec.sequence.max_time_s = 2.0;
  for (ParachuteSpec& p : spec.parachutes) {
    if (p.kind != ParachuteKind::kDrogue || segments == 0) continue;
    RiserSpec::Line line;
    line.segments = segments;
    p.riser.line = line;
  }
  const Model model = buildModel(spec);
  RunOptions options;
  options.seed = 1;
  Simulation sim(model, options);
  const CaseResult r = sim.run();
  for (const RiserPeak& p : r.peak_tension) {
    if (p.name == "drogue_1") return p.snatch.tension_N;
  }
  FAIL("no drogue_1 riser");
  return 0;
}

}  // namespace

TEST_CASE("line snatch: the nominal drogue snatch converges with the segment count, below the two-point riser's") {
  if (!test::kFullStudy) return;  // four 2 s flights with lines: the Release suite's (test_budget.h)
  // Measured (kN): 64.4, 71.5, 71.8, 71.9 and 72.0 at 20, 40, 80, 160 and 320 segments at the
  // shipped 2.5 ms; 73.5 and 73.3 at 80 and 160 segments at 0.5 ms. From 40 segments on the spread
  // is 0.7 %, and the step moves it 2.2 %: 3 % holds the segment count's convergence with the
  // step's error beside it. 20 segments (1.5 m) are too coarse for the bow's last straightening.
  const double coarse = drogueSnatch(40), mid = drogueSnatch(80), fine = drogueSnatch(160);
  const double two_point = drogueSnatch(0);
  CAPTURE(coarse);
  CAPTURE(mid);
  CAPTURE(two_point);
  CHECK(fine == doctest::Approx(mid).epsilon(0.03));
  CHECK(fine == doctest::Approx(coarse).epsilon(0.03));
  // The two-point riser meets its length at once with the whole closing speed (104.7 kN, c v); the
  // line is laid in a bow by the air and takes its load as it is pulled straight.
  CHECK(two_point > fine);
  CHECK(fine > 0.5 * two_point);
}
