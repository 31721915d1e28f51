// Without parachutes and with pitch damping, the capsule converges to its free-flight trim.
#include <doctest/doctest.h>

#include <cmath>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

TEST_CASE("free flight converges to the trim angle of attack from the tables") {
  ScenarioSpec scene = test::quiet(test::shippedScene("nominal.xml"));
  // No parachute deploys; a damping table with Cmq = -2 everywhere (tests/sim/data) so the motion
  // decays instead of meeting the destabilising spike of the shipped table.
  for (ParachuteSpec& p : scene.parachutes) p.deploy_altitude_m = -1e9;
  scene.vehicle.aero.damping_table = test::sourcePath("tests/sim/data/damped_cmq.csv");
  scene.initial.altitude_m = 20000.0;
  scene.initial.alpha_rad = 140.0 * kDegToRad;
  const Model model = buildModel(scene);
  Simulation sim(model, RunOptions{});
  double late_max = 0;
  while (sim.time() < 45.0 && !sim.finished()) {
    sim.step();
    if (sim.time() > 40.0) late_max = std::max(late_max, std::abs(sim.sample().alpha_rad * kRadToDeg - model.derived.trim_alpha_deg));
  }
  MESSAGE("alpha " << sim.sample().alpha_rad * kRadToDeg << " deg, trim " << model.derived.trim_alpha_deg
                   << ", max deviation over 40-45 s " << late_max << " deg");
  // Measured with Cmq = -0.5 at these conditions (15-20 km, 200 m/s), the envelope decays with a
  // time constant of about 18 s; Cmq = -2 makes it about 4.5 s, so a 25 deg initial offset is
  // below 25 exp(-40 / 4.5) ~ 0.003 deg by 40 s. 0.5 deg leaves room for the slow drift of the
  // oscillation centre as q changes along the fall, and fails for a wrong trim or a wrong sign.
  CHECK(late_max < 0.5);
}
