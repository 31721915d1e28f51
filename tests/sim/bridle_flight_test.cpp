// Drogues on three-leg bridles flown (issue 18): the shipped nominal scene without wind or
// turbulence, each drogue's riser from a confluence held by three legs. With every leg taut the
// bridle is a fixed point, and flies as an attach point there; swung out of its legs' cone, a leg
// goes slack; each leg's peak is reported, and together they carry the riser's.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "scene_fixture.h"
#include "sim/simulation.h"

using namespace chutesim;

namespace {

ParachuteSpec& drogueOf(ScenarioSpec& s) {
  for (ParachuteSpec& p : s.parachutes) {
    if (p.kind == ParachuteKind::kDrogue) return p;
  }
  throw std::logic_error("no drogue");
}

// Three legs of 0.5 m from anchors on a 0.3 m circle about the drogue's pull in the hang (`pull`,
// body axes), set back 0.4 m from the point `apex_shift` beyond the attach point: while the pull
// stays within the legs' cone (half-angle 36.9 deg) all three are taut and the confluence is at
// that point.
ScenarioSpec bridled(const Vec3& pull, const Vec3& apex_shift) {
  ScenarioSpec s = test::quiet(test::shippedScene("nominal.xml"));
  ParachuteSpec& d = drogueOf(s);
  const Vec3 n = pull.normalized();
  const Vec3 e1 = n.cross(Vec3::UnitY()).normalized(), e2 = n.cross(e1);
  d.canopy_legs.clear();
  for (const Vec3& a : d.attach_m) {
    std::vector<BridleLegSpec> legs;
    for (int k = 0; k < 3; ++k) {
      const double t = 2.0 * kPi * k / 3.0;
      legs.push_back({a + apex_shift - 0.4 * n + 0.3 * (std::cos(t) * e1 + std::sin(t) * e2), 0.5, {}});
    }
    d.canopy_legs.push_back(legs);
  }
  return s;
}

// The drogues' pull in the shipped scene's hang: downstream, at the derived hang angle.
Vec3 hangPull() {
  const double hang = buildModel(test::quiet(test::shippedScene("nominal.xml"))).derived.hang_alpha_deg * kDegToRad;
  return -Vec3(std::cos(hang), 0.0, std::sin(hang));
}

// The mean total angle of attack over the last `span_s` before the window opens.
struct HangMean : SnapshotSink {
  double from_s = 0, to_s = 0, sum = 0;
  int n = 0;
  void snapshot(const Snapshot& s) override {
    if (s.t_s < from_s || s.t_s > to_s) return;
    sum += s.alpha_total_deg;
    ++n;
  }
};

double flownHang(const ScenarioSpec& s, double span_s) {
  const CaseResult first = Simulation(buildModel(s), RunOptions{}).run();
  HangMean sink;
  sink.to_s = first.window_open_time_s;
  sink.from_s = sink.to_s - span_s;
  RunOptions options;
  options.snapshots = &sink;
  options.snapshot_every = 1;
  Simulation(buildModel(s), options).run();
  REQUIRE(sink.n > 100);
  return sink.sum / sink.n;
}

}  // namespace

TEST_CASE("bridled drogues: all legs taut, the bridle flies as an attach point at its apex") {
  // A bridle whose legs all stay taut holds its confluence still (the pull swings +-2.5 deg in the
  // hang, inside the legs' 36.9 deg cone): a fixed point, as an attach point there is. Its apex 10 cm
  // beyond the pack moves the hang by 1.5 deg; the unbridled riser from the apex, its pack there
  // too, must derive the same hang (to the confluence's round-off) and fly the same one (to the
  // packs' different places: the mortars fire 10 cm apart).
  const Vec3 shift(0, 0, 0.10);
  const ScenarioSpec bridle = bridled(hangPull(), shift);
  ScenarioSpec apex = test::quiet(test::shippedScene("nominal.xml"));
  for (Vec3& a : drogueOf(apex).attach_m) a += shift;
  const Model bridle_model = buildModel(bridle), apex_model = buildModel(apex);
  const double plain_hang = buildModel(test::quiet(test::shippedScene("nominal.xml"))).derived.hang_alpha_deg;
  CHECK(std::abs(bridle_model.derived.hang_alpha_deg - plain_hang) > 1.0);
  CHECK(bridle_model.derived.hang_alpha_deg == doctest::Approx(apex_model.derived.hang_alpha_deg).epsilon(1e-9));
  CHECK(bridle_model.derived.attach_radius_m == doctest::Approx(apex_model.derived.attach_radius_m).epsilon(1e-12));
  // The flown mean over the last 5 s before the window, about 2.5 periods: the packs' 10 cm moves
  // the deployment, not the hang it settles into (measured 0.01 deg).
  CHECK(flownHang(bridle, 5.0) == doctest::Approx(flownHang(apex, 5.0)).epsilon(0.05 / 150.0));
}

TEST_CASE("bridled drogues: a bridle whose confluence is the attach point flies the unbridled flight") {
  // All legs taut and the apex at the attach point: the same riser from (to round-off) the same point.
  const ScenarioSpec plain = test::quiet(test::shippedScene("nominal.xml"));
  const ScenarioSpec bridle = bridled(hangPull(), Vec3::Zero());
  CHECK(buildModel(bridle).derived.hang_alpha_deg == doctest::Approx(buildModel(plain).derived.hang_alpha_deg).epsilon(1e-9));
  const CaseResult with = Simulation(buildModel(bridle), RunOptions{}).run();
  const CaseResult without = Simulation(buildModel(plain), RunOptions{}).run();
  CHECK(with.release_time_s == without.release_time_s);
  CHECK(with.min_alpha_total_deg == doctest::Approx(without.min_alpha_total_deg).epsilon(1e-6));
}

TEST_CASE("bridled drogues: each leg's peak is reported, and together they can carry the riser's") {
  const CaseResult r = Simulation(buildModel(bridled(hangPull(), Vec3::Zero())), RunOptions{}).run();
  int bridles = 0;
  for (const RiserPeak& p : r.peak_tension) {
    if (p.name.rfind("drogue_", 0) != 0) {
      CHECK(p.leg_peak_N.empty());
      continue;
    }
    ++bridles;
    REQUIRE(p.leg_peak_N.size() == 3);
    double sum = 0;
    for (double t : p.leg_peak_N) {
      CHECK(t > 0);
      CHECK(t < 2.0 * p.tension_N);
      sum += t;
    }
    // sum t_i e_i = T at every step: |T| <= sum t_i, and each leg's peak is at least its tension then.
    CHECK(sum >= p.tension_N * (1 - 1e-12));
  }
  CHECK(bridles == 2);
  CHECK(r.release_time_s > 0);
  CHECK(r.main_inflation_reached);
}

TEST_CASE("bridled drogues: swung out of the legs' cone, a leg goes slack and the others carry it") {
  // The bridle turned 30 deg from the pull: in the hang one or two legs are slack, the confluence
  // off the apex, and it moves with every swing.
  const Vec3 pull = hangPull();
  const Vec3 turned = Eigen::AngleAxisd(30.0 * kDegToRad, Vec3::UnitY()) * pull;
  const CaseResult r = Simulation(buildModel(bridled(turned, Vec3::Zero())), RunOptions{}).run();
  for (const RiserPeak& p : r.peak_tension) {
    if (p.name.rfind("drogue_", 0) != 0) continue;
    REQUIRE(p.leg_peak_N.size() == 3);
    const double least = *std::min_element(p.leg_peak_N.begin(), p.leg_peak_N.end());
    const double most = *std::max_element(p.leg_peak_N.begin(), p.leg_peak_N.end());
    CHECK(least < 0.5 * most);  // unequal: not the symmetric share of an axial pull
  }
  CHECK(r.release_time_s > 0);
}
