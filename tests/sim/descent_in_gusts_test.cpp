// Descent under the mains in Dryden turbulence against closed forms (docs/limitations.md: the
// splashdown scenes land slower in light turbulence than in still air). The vertical gust is the
// first-order Dryden filter (MIL-F-8785C), correlation time T = L / V (533 m at 8-10 m/s: about a
// minute), while the cluster answers a change of its air-relative speed with the time constant of
// its linearised drag, tau = M V_t / (2 m g) (dD/dV = 2 m g / V_t; M the inertia, apparent mass
// included, m the weight's mass): about 1 s. So the cluster rides with the air:
// - its air-relative descent is the still-air quasi-steady terminal velocity V_t = sqrt(2 m g /
//   (rho sum CdS)) (opening_loads_test.cpp holds it in still air);
// - what is left of the gust in it, r = -v_rel,z - V_t, is the gust through the high-pass
//   tau s / (1 + tau s), of standard deviation sigma sqrt(tau / (tau + T)) for a first-order gust;
// - its inertial descent is V_t less the vertical gust: a landing in an updraft is slower.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "aero/canopy_aero.h"
#include "descent_closed_form.h"
#include "scene_fixture.h"
#include "sim/simulation.h"
#include "test_budget.h"

using namespace chutesim;

namespace {

struct GustDescent {
  double offset_mean_mps = 0;  // mean of r over the descent on full mains
  double offset_std_mps = 0;   // its standard deviation
  double closed_std_mps = 0;   // sigma sqrt(tau / (tau + T)), tau / (tau + T) averaged over the descent
  double gust_std_mps = 0;     // the vertical gust's own, over the same time
  double vt_mps = 0;           // mean quasi-steady terminal velocity
  long samples = 0;
  double landing_speed_mps = 0;   // the run's landing vertical speed (positive down)
  double landing_updraft_mps = 0;  // the vertical gust then (positive up)
  double landing_vt_mps = 0;       // the quasi-steady terminal velocity then
};

GustDescent fly(const ScenarioSpec& s, std::uint64_t seed) {
  const Model model = buildModel(s);
  RunOptions options;
  options.seed = seed;
  Simulation sim(model, options);
  const test::MainsCluster cluster = test::mainsCluster(s);
  const double weight_mass = cluster.weight_mass_kg, cds = cluster.drag_area_m2;
  const double sigma = DrydenTurbulence(s.turbulence, 1).sigma_mps();
  GustDescent g;
  double sum_r = 0, sum_rr = 0, sum_w = 0, sum_ww = 0, sum_fraction = 0, sum_vt = 0;
  while (!sim.finished()) {
    sim.step();
    const CaseResult& result = sim.result();
    const CapsuleSample& c = sim.sample();
    const double capsule_cds = test::capsuleDragArea_m2(model, c);
    const double vt = std::sqrt(2.0 * weight_mass * s.gravity_mps2 / (c.density_kgpm3 * (cds + capsule_cds)));
    const Vec3 v_rel = c.attitude * c.air_velocity_body;
    const double w = c.velocity_mps.z() - v_rel.z() - c.wind_mean_mps.z();  // the vertical gust
    g.landing_updraft_mps = w;
    g.landing_vt_mps = vt;
    // From 40 s after the release: the mains are full open from about 16 s on.
    if (result.release_time_s < 0 || sim.time() < result.release_time_s + 40.0) continue;
    double inertia = s.vehicle.mass_kg;
    for (const ParachuteSpec& p : s.parachutes) {
      if (p.kind == ParachuteKind::kDrogue) continue;
      const double ma = apparentMass(p.apparent_mass_coeff, c.density_kgpm3, p.nominal_diameter_m * p.inflated_diameter_ratio, 1.0);
      inertia += (p.canopy_mass_kg + ma) * static_cast<double>(p.attach_m.size());
    }
    const double tau = inertia * vt / (2.0 * weight_mass * s.gravity_mps2);
    const double T = s.turbulence.length_scale_m / c.airspeed_mps;
    const double r = -v_rel.z() - vt;
    sum_r += r;
    sum_rr += r * r;
    sum_w += w;
    sum_ww += w * w;
    sum_fraction += tau / (tau + T);
    sum_vt += vt;
    ++g.samples;
  }
  const CaseResult& result = sim.result();
  REQUIRE(result.landed);
  REQUIRE(g.samples > 10000);
  const double n = static_cast<double>(g.samples);
  g.offset_mean_mps = sum_r / n;
  g.offset_std_mps = std::sqrt(sum_rr / n - g.offset_mean_mps * g.offset_mean_mps);
  g.gust_std_mps = std::sqrt(sum_ww / n - (sum_w / n) * (sum_w / n));
  g.closed_std_mps = sigma * std::sqrt(sum_fraction / n);
  g.vt_mps = sum_vt / n;
  g.landing_speed_mps = result.landing_vertical_speed_mps;
  return g;
}

void checkRidesWithTheAir(const GustDescent& g) {
  MESSAGE("air-relative descent - V_t: mean " << g.offset_mean_mps << " std " << g.offset_std_mps << " m/s (closed form "
                                             << g.closed_std_mps << "), gust std " << g.gust_std_mps << ", V_t "
                                             << g.vt_mps << "; landing " << g.landing_speed_mps << " m/s in an updraft of "
                                             << g.landing_updraft_mps << " (V_t " << g.landing_vt_mps << ")");
  // The drag balance holds in gusts: 1 % of V_t. Still air is 0.4 % off (the canopies' swing and the
  // thickening air, as in the still-air test); the gusts add only the second order of what is left
  // of them (r^2 / V_t^2, 0.05 %). Measured 0.1-0.3 %.
  CHECK(std::abs(g.offset_mean_mps) < 0.01 * g.vt_mps);
  // The lag's spread: measured 1.04-1.13 times the closed form over five cases of two vehicles. The
  // closed form takes the cluster as one body with linearised drag (the capsule hangs below the
  // canopies on elastic risers, and the horizontal gusts enter |v_rel|); 0.8-1.25 admits that and the
  // seed-to-seed spread (+-5 %). A cluster that did not ride with the air would be off by the
  // gust's own spread, 5-9 times the closed form here.
  CHECK(g.offset_std_mps > 0.8 * g.closed_std_mps);
  CHECK(g.offset_std_mps < 1.25 * g.closed_std_mps);
  CHECK(g.gust_std_mps > 4.0 * g.closed_std_mps);  // the test has teeth: the gusts were there
  // At the landing the cluster still rides with the air: its vertical speed is V_t less the updraft,
  // to within 3 times the lag's spread and the drag balance's 1 %. Measured 0.02-0.2 m/s.
  CHECK(std::abs(g.landing_speed_mps + g.landing_updraft_mps - g.landing_vt_mps) <
        3.0 * g.closed_std_mps + 0.01 * g.landing_vt_mps);
}

}  // namespace

TEST_CASE("descent in gusts: the cluster rides with the air, its air-relative descent still V_t, what is left of the gust "
          "the first-order lag's, a landing's speed V_t less the updraft") {
  SUBCASE("Orion-like, light turbulence, no mean wind") {
    ScenarioSpec s = test::quiet(test::shippedScene("splashdown.xml"));
    s.turbulence.intensity = TurbulenceIntensity::kLight;
    for (std::uint64_t seed = 1; seed <= (test::kFullStudy ? 4u : 1u); ++seed) {
      CAPTURE(seed);
      checkRidesWithTheAir(fly(s, seed));
    }
  }
  SUBCASE("Apollo-like, as shipped: light turbulence in a sheared wind") {
    checkRidesWithTheAir(fly(test::shippedScene("apollo/splashdown.xml"), 1));
  }
}
