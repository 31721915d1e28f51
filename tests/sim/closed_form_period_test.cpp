// The closed-form periods of eq. 25-26 against the period measured from a simulated time history by
// zero crossings, as the paper does with an FFT of the BET (figure 7).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

TEST_CASE("closed-form alpha and beta periods under one drogue against the simulated ones") {
  ScenarioSpec scene = test::quiet(test::shippedScene("drogue_failure.xml"));
  const Model model = buildModel(scene);
  Simulation sim(model, RunOptions{});
  // Record alpha over the full-open ride (from 5 s after the last disreef to the window).
  std::vector<double> t, a, b, q;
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
    b.push_back(sim.sample().beta_rad);
    q.push_back(sim.sample().qbar_Pa);
  }
  REQUIRE(t.size() > 2000);
  // Mean period from the upward crossings of a signal through its mean over the record.
  const auto period = [&](const std::vector<double>& x, size_t* cycles) {
    double mean = 0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    std::vector<double> up;
    for (size_t i = 1; i < x.size(); ++i) {
      if (x[i - 1] < mean && x[i] >= mean) up.push_back(t[i - 1] + (mean - x[i - 1]) / (x[i] - x[i - 1]) * (t[i] - t[i - 1]));
    }
    *cycles = up.size() > 1 ? up.size() - 1 : 0;
    return up.size() > 1 ? (up.back() - up.front()) / static_cast<double>(up.size() - 1) : 0.0;
  };
  size_t cycles = 0, cycles_beta = 0;
  const double measured = period(a, &cycles);
  const double measured_beta = period(b, &cycles_beta);
  REQUIRE(cycles >= 5);
  REQUIRE(cycles_beta >= 5);
  // eq. 25-26 at the mean dynamic pressure of the record.
  double qbar = 0;
  for (double x : q) qbar += x / static_cast<double>(q.size());
  const DerivedQuantities& d = model.derived;
  const double closed = d.period_alpha_s * std::sqrt(d.qbar_Pa / qbar);  // T scales as q^-1/2
  const double closed_beta = d.period_beta_s * std::sqrt(d.qbar_Pa / qbar);
  MESSAGE("alpha period: measured " << measured << " s over " << cycles << " cycles, closed form " << closed << " s");
  MESSAGE("beta period: measured " << measured_beta << " s over " << cycles_beta << " cycles, closed form " << closed_beta << " s");
  // The closed form neglects what the multibody has: the attach-point damping of eq. 1, the
  // canopy's own pendulum motion on a 30 m elastic riser, the coupling with beta and roll, and the
  // nonlinearity of Cm at this amplitude. The paper sees the same size of difference between its
  // closed form (2.18 s) and the BET ("just above 2 s", figure 7). 10 % is that allowance.
  CHECK(measured == doctest::Approx(closed).epsilon(0.10));
  CHECK(measured_beta == doctest::Approx(closed_beta).epsilon(0.10));
}
