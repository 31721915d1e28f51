// The factory of plain parameters (chutesim/sdr/strategy_factory.h, issue 16): every strategy is
// built from a team's own numbers, flies exactly as the strategy built from its parameter struct,
// starts at the structs' defaults, and names the first bad field of any bad input.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "chutesim/sdr/strategy_factory.h"
#include "strategy_test_support.h"
#include "vehicle_data_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A drogue-ride pitch oscillation (strategy_test_support.h) in the predictor tests' air.
NavState frame(int k) {
  NavState n = pitchOscillation(k * kDt40Hz, 0.3, 2.0 * kPi / 2.18, 1.0, 20.0);
  n.r_radps = 0.05 * std::cos(0.7 * k * kDt40Hz);
  n.qbar_Pa = kQbar;
  n.vinf_mps = kVinf;
  return n;
}

// Every field of two decisions, bit for bit (NaN equal to NaN).
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
bool sameDecision(const Decision& a, const Decision& b) {
  const Telemetry &s = a.telemetry, &t = b.telemetry;
  return a.release == b.release && a.reason == b.reason && a.events == b.events && same(s.rss_rate_radps, t.rss_rate_radps) &&
         same(s.rss_pct, t.rss_pct) && same(s.pitch_pct, t.pitch_pct) && same(s.t_go_s, t.t_go_s) &&
         same(s.energy_now_J, t.energy_now_J) && same(s.energy_min_J, t.energy_min_J) &&
         same(s.score_now_deg, t.score_now_deg) && same(s.score_best_deg, t.score_best_deg) &&
         s.predictor_steps == t.predictor_steps && s.rss_condition == t.rss_condition &&
         s.pitch_condition == t.pitch_condition;
}

// Frames until the first release of either, with every decision compared.
int framesAlike(Strategy& a, Strategy& b, int frames) {
  a.reset();
  b.reset();
  for (int k = 0; k < frames; ++k) {
    const Decision da = a.step(frame(k)), db = b.step(frame(k));
    if (!sameDecision(da, db)) return k;
    if (da.release) return frames;
  }
  return frames;
}

// The factory's cm_alpha is one period (it wraps): the reference flies the same table.
PredictorParams referencePredictor() {
  PredictorParams p = linearParams();
  p.vehicle.cm_alpha.periodic = true;
  p.vehicle.cm_alpha.finalize();
  p.vehicle.cn_beta.finalize();
  return p;
}

ReleaseSettings testSettings() {
  ReleaseSettings s;
  s.predictor_step_s = linearParams().step_s;
  s.predictor_march_step_s = linearParams().march_step_s;
  s.free_flight_horizon_s = 2.9;
  return s;
}

}  // namespace

TEST_CASE("factory: the predictor and the robust strategy built from plain numbers decide as those built from their structs") {
  const LinearVehicleData data;
  const ReleaseSettings settings = testSettings();

  BuiltStrategy predictor = makeStrategy("predictor", data.vehicle, settings);
  REQUIRE(predictor.status.ok());
  PredictorStrategy reference(referencePredictor());
  CHECK(framesAlike(*predictor.strategy, reference, 800) == 800);

  BuiltStrategy robust = makeStrategy("robust", data.vehicle, settings);
  REQUIRE(robust.status.ok());
  RobustParams rp;
  rp.vehicle = referencePredictor().vehicle;
  StaticTable& cmq = rp.vehicle.cmq_alpha_total;
  cmq.n = 3;
  for (int i = 0; i < 3; ++i) {
    cmq.x[static_cast<std::size_t>(i)] = data.cmq_x[static_cast<std::size_t>(i)];
    cmq.y[static_cast<std::size_t>(i)] = data.cmq_y[static_cast<std::size_t>(i)];
  }
  cmq.finalize();
  rp.free_flight_s = 2.9;
  RobustStrategy robust_reference(rp);
  CHECK(framesAlike(*robust.strategy, robust_reference, 800) == 800);

  // The predictor flies the paper's model: the damping table given for the robust strategy is not in it.
  PredictorParams p;
  REQUIRE(predictorParams(data.vehicle, settings, p).ok());
  CHECK(p.vehicle.cmq_alpha_total.n == 0);
  CHECK(p.vehicle.cm_alpha.periodic);
  CHECK_FALSE(p.vehicle.cn_beta.periodic);
}

TEST_CASE("factory: time, baseline and modified from the settings, which start at the parameter structs' defaults") {
  const LinearVehicleData data;
  ReleaseSettings s;
  const ModifiedParams modified;
  const BaselineParams baseline;
  CHECK(s.trigger_pct == baseline.trigger_pct);
  CHECK(1.0 / s.rate_hz == baseline.period_s);
  CHECK(s.pitch_band_pct == modified.pitch_band_pct);
  CHECK(s.fallback_after_s == modified.fallback_after_s);
  CHECK(s.pitch_rate_increasing == 0);
  CHECK(s.free_flight_horizon_s == 0.0);  // vehicle-specific: the robust strategy refuses it unset

  s.trigger_pct = 20.0;
  s.pitch_rate_increasing = 1;
  ModifiedParams mp;
  REQUIRE(modifiedParams(s, mp).ok());
  CHECK(mp.trigger_pct == 20.0);
  CHECK(mp.direction == PitchDirection::kIncreasing);
  ModifiedStrategy modified_reference(mp);
  BuiltStrategy built = makeStrategy("modified", data.vehicle, s);
  REQUIRE(built.status.ok());
  CHECK(std::string(built.strategy->name()) == "modified");
  CHECK(framesAlike(*built.strategy, modified_reference, 800) == 800);

  for (const char* name : {"time", "baseline"}) {
    BuiltStrategy b = makeStrategy(name, data.vehicle, s);
    REQUIRE(b.status.ok());
    CHECK(std::string(b.strategy->name()) == name);
  }
  // The settings alone: a strategy without a vehicle model builds from a vehicle left empty.
  CHECK(makeStrategy("baseline", VehicleData{}, s).status.ok());
  CHECK_FALSE(makeStrategy("predictor", VehicleData{}, s).status.ok());
}

TEST_CASE("factory: each bad input is refused with its status and the field at fault") {
  struct Case {
    const char* strategy;
    std::function<void(LinearVehicleData&, ReleaseSettings&)> spoil;
    int status;
    const char* field;
  };
  std::vector<double> too_long(kMaxTablePoints + 1);
  for (std::size_t i = 0; i < too_long.size(); ++i) too_long[i] = 1e-3 * static_cast<double>(i);
  const Case cases[] = {
      {"oracle", [](auto&, auto&) {}, CHUTESIM_SDR_UNKNOWN_STRATEGY, "strategy"},
      {"predictor", [](auto& d, auto&) { d.vehicle.reference_area_m2 = kNaN; }, CHUTESIM_SDR_BAD_PARAMETER, "vehicle.reference_area_m2"},
      {"predictor", [](auto& d, auto&) { d.vehicle.iyy_kgm2 = -1.0; }, CHUTESIM_SDR_BAD_PARAMETER, "vehicle.iyy_kgm2"},
      {"robust", [](auto& d, auto&) { d.vehicle.drogue_attach_arm_m[2] = std::numeric_limits<double>::infinity(); }, CHUTESIM_SDR_BAD_PARAMETER, "vehicle.drogue_attach_arm_m"},
      {"predictor", [](auto& d, auto&) { d.cm_x[1] = d.cm_x[0]; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cm_alpha.x_rad"},
      {"predictor", [](auto& d, auto&) { d.cm_x[1] = d.cm_x[0] + 2.0 * kPi; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cm_alpha.x_rad"},
      {"predictor", [](auto& d, auto&) { d.cn_y[0] = kNaN; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cn_beta.y"},
      {"predictor", [](auto& d, auto&) { d.cn_x[1] = 2.0; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cn_beta.x_rad"},
      {"predictor", [](auto& d, auto&) { d.vehicle.cn_beta.points = 1; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cn_beta.x_rad"},
      {"predictor", [](auto& d, auto&) { d.vehicle.cm_alpha.y = nullptr; }, CHUTESIM_SDR_NULL_ARGUMENT, "vehicle.cm_alpha.y"},
      {"robust", [](auto& d, auto&) { d.cmq_x[2] = 4.0; }, CHUTESIM_SDR_BAD_TABLE, "vehicle.cmq_alpha_total.x_rad"},
      {"predictor", [](auto& d, auto&) { d.vehicle.alpha_trim_rad = 7.0; }, CHUTESIM_SDR_BAD_PARAMETER, "vehicle.alpha_trim_rad"},
      {"baseline", [](auto&, auto& s) { s.rate_hz = 0.0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.rate_hz"},
      {"time", [](auto&, auto& s) { s.release_latency_s = -0.1; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.release_latency_s"},
      {"baseline", [](auto&, auto& s) { s.trigger_pct = 101.0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.trigger_pct"},
      {"modified", [](auto&, auto& s) { s.pitch_rate_increasing = 2; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.pitch_rate_increasing"},
      {"modified", [](auto&, auto& s) { s.fallback_after_s = kNaN; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.fallback_after_s"},
      {"predictor", [](auto&, auto& s) { s.predictor_step_s = 0.0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.predictor_step_s"},
      {"predictor", [](auto&, auto& s) { s.predictor_max_steps = 0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.predictor_max_steps"},
      {"robust", [](auto&, auto& s) { s.free_flight_horizon_s = 0.0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.free_flight_horizon_s"},
      {"robust", [](auto&, auto& s) { s.robust_max_candidates = kMaxCandidates + 1; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_max_candidates"},
      {"robust", [](auto&, auto& s) { s.robust_free_step_s = -1.0; }, CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_free_step_s"},
  };
  for (const Case& c : cases) {
    LinearVehicleData data;
    ReleaseSettings settings = testSettings();
    c.spoil(data, settings);
    CAPTURE(c.field);
    const BuiltStrategy b = makeStrategy(c.strategy, data.vehicle, settings);
    CHECK(b.strategy == nullptr);
    CHECK(b.status.status == c.status);
    CHECK(std::string(b.status.bad_field) == c.field);
  }
  // Too many points: refused before any is read.
  LinearVehicleData data;
  data.vehicle.cm_alpha = {too_long.data(), too_long.data(), static_cast<int32_t>(too_long.size())};
  const BuiltStrategy b = makeStrategy("predictor", data.vehicle, testSettings());
  CHECK(b.status.status == CHUTESIM_SDR_BAD_TABLE);
  CHECK(std::string(b.status.bad_field) == "vehicle.cm_alpha.x_rad");
  // Without the damping table the robust strategy flies the paper's model (an ablation, issue 15).
  LinearVehicleData no_cmq;
  no_cmq.vehicle.cmq_alpha_total.points = 0;
  CHECK(makeStrategy("robust", no_cmq.vehicle, testSettings()).status.ok());
}
