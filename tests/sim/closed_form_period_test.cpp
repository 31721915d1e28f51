// The closed-form periods of eq. 25-26 against the period measured from a simulated time history by
// zero crossings, as the paper does with an FFT of the BET (figure 7).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

TEST_CASE("closed-form alpha period under one drogue against the simulated one") {
  ScenarioSpec scene = test::quiet(test::shippedScene("drogue_failure.xml"));
  const Model model = buildModel(scene);
  Simulation sim(model, RunOptions{});
  // Record alpha over the full-open ride (from 5 s after the last disreef to the window).
  std::vector<double> t, a, q;
  const ParachuteSpec* drogue = nullptr;
  for (const ParachuteSpec& p : scene.parachutes) {
    if (p.kind == ParachuteKind::kDrogue) drogue = &p;
  }
  REQUIRE(drogue);
  double full_open = 0;
  for (const StageSpec& st : drogue->stages) full_open += st.delay_s;
  while (sim.phase() != FlightPhase::kWindow && !sim.finished()) {
    sim.step();
    if (sim.time() < full_open + 8.0) continue;
    t.push_back(sim.time());
    a.push_back(sim.sample().alpha_rad);
    q.push_back(sim.sample().qbar_Pa);
  }
  REQUIRE(t.size() > 2000);
  // Zero crossings of alpha about its running mean (mean over the record).
  double mean = 0;
  for (double x : a) mean += x / static_cast<double>(a.size());
  std::vector<double> up;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i - 1] < mean && a[i] >= mean) up.push_back(t[i - 1] + (mean - a[i - 1]) / (a[i] - a[i - 1]) * (t[i] - t[i - 1]));
  }
  REQUIRE(up.size() >= 6);
  const double measured = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  // eq. 25-26 at the mean dynamic pressure of the record.
  double qbar = 0;
  for (double x : q) qbar += x / static_cast<double>(q.size());
  const DerivedQuantities& d = model.derived;
  const double closed = d.period_alpha_s * std::sqrt(d.qbar_Pa / qbar);  // T scales as q^-1/2
  MESSAGE("alpha period: measured " << measured << " s over " << up.size() - 1 << " cycles, closed form " << closed << " s");
  // The closed form neglects what the multibody has: the attach-point damping of eq. 1, the
  // canopy's own pendulum motion on a 30 m elastic riser, the coupling with beta and roll, and the
  // nonlinearity of Cm at this amplitude. The paper sees the same size of difference between its
  // closed form (2.18 s) and the BET ("just above 2 s", figure 7). 10 % is that allowance.
  CHECK(measured == doctest::Approx(closed).epsilon(0.10));
}
