// The descent under one drogue against the analytic terminal velocity.
#include <doctest/doctest.h>

#include <cmath>

#include "descent_closed_form.h"
#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

TEST_CASE("terminal velocity under the drogue matches mg = q (CdS_chute + CdS_capsule)") {
  const Model model = buildModel(test::quiet(test::shippedScene("drogue_failure.xml")));
  Simulation sim(model, RunOptions{});
  const ScenarioSpec& s = model.scene;
  double weight = s.vehicle.mass_kg * s.gravity_mps2;
  double chute_cds = 0;
  for (const ParachuteSpec& p : s.parachutes) {
    if (p.kind != ParachuteKind::kDrogue) continue;
    weight += p.canopy_mass_kg * s.gravity_mps2;  // one drogue flies: drogue_2 fails
    chute_cds = p.stages.back().drag_area_m2;
    break;
  }
  // Average both sides over the 4.4 s (two periods of the hang oscillation) before the window.
  double sum_sim = 0, sum_analytic = 0;
  int n = 0;
  while (sim.phase() != FlightPhase::kWindow && !sim.finished()) {
    sim.step();
    const CapsuleSample& c = sim.sample();
    if (c.altitude() > s.sequence.window.open_altitude_m + 4.4 * 70.0) continue;
    // Quasi-steady terminal speed at this altitude with the capsule drag at its current attitude...
    const double capsule_cds = test::capsuleDragArea_m2(model, c);
    const double v_eq = std::sqrt(2.0 * weight / (c.density_kgpm3 * (chute_cds + capsule_cds)));
    // ...corrected for the deceleration as the air thickens: m dV/dt = -V dV_eq/dh * m, with
    // dV_eq/dh = V_eq / (2 H) and H the local density scale height.
    const double rho_up = model.atmosphere.at(c.altitude() + 50.0).density_kgpm3;
    const double rho_dn = model.atmosphere.at(c.altitude() - 50.0).density_kgpm3;
    const double inv_h = -(rho_up - rho_dn) / 100.0 / c.density_kgpm3;
    const double mass = weight / s.gravity_mps2;
    const double decel = v_eq * (0.5 * v_eq * inv_h) ;
    sum_analytic += v_eq * std::sqrt(1.0 + mass * decel / weight);
    sum_sim += c.airspeed_mps;
    ++n;
  }
  REQUIRE(n > 1000);
  const double ratio = sum_sim / sum_analytic;
  MESSAGE("simulated / analytic terminal speed = " << ratio << " over " << n << " steps");
  // Residuals the analytic form leaves out: the canopy's apparent-mass and riser-stretch dynamics,
  // and the drag of a capsule whose attitude oscillates +-15 deg about the hang angle (the average
  // of the drag is not the drag of the average). Each is a few tenths of a percent at most.
  CHECK(ratio == doctest::Approx(1.0).epsilon(0.005));
}
