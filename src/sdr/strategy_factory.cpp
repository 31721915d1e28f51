// Every strategy from plain parameters (chutesim/sdr/strategy_factory.h). Each number is checked
// against the range the strategies assume; the first bad one is named. Runs at initialisation
// only: it copies the tables into the strategy's fixed arrays and allocates the strategy.
#include "chutesim/sdr/strategy_factory.h"

#include <cmath>
#include <new>

#include "chutesim/math_constants.h"

namespace chutesim::sdr {
namespace {

BuildStatus bad(int status, const char* field) { return BuildStatus{status, field}; }

// v finite and in [lo, hi] (lo excluded when `open_lo`).
bool inRange(double v, double lo, double hi, bool open_lo = false) {
  return std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
}

// The longest step or horizon any setting may ask for, s: a minute is far past any release window.
constexpr double kMaxDuration_s = 60.0;

BuildStatus checkCommon(const chutesim_sdr_settings& s) {
  if (!inRange(s.rate_hz, 0.0, 10000.0, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.rate_hz");
  if (!inRange(s.release_latency_s, 0.0, kMaxDuration_s)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.release_latency_s");
  return {};
}

// A table copied into `out`; x strictly increasing and finite, y finite. `periodic`: x spans less
// than one period of 2 pi, the table closing on its first point (alpha). [lo, hi]: where x must lie.
BuildStatus copyTable(const chutesim_sdr_table& in, bool periodic, double lo, double hi, bool optional,
                      const char* x_field, const char* y_field, StaticTable& out) {
  if (optional && in.points == 0) {
    out = StaticTable{};
    return {};
  }
  if (in.points < 2 || in.points > kMaxTablePoints) return bad(CHUTESIM_SDR_BAD_TABLE, x_field);
  if (in.x_rad == nullptr) return bad(CHUTESIM_SDR_NULL_ARGUMENT, x_field);
  if (in.y == nullptr) return bad(CHUTESIM_SDR_NULL_ARGUMENT, y_field);
  const int n = in.points;
  for (int i = 0; i < n; ++i) {
    if (!inRange(in.x_rad[i], lo, hi)) return bad(CHUTESIM_SDR_BAD_TABLE, x_field);
    if (i > 0 && !(in.x_rad[i] > in.x_rad[i - 1])) return bad(CHUTESIM_SDR_BAD_TABLE, x_field);
    if (!std::isfinite(in.y[i])) return bad(CHUTESIM_SDR_BAD_TABLE, y_field);
  }
  if (periodic && !(in.x_rad[n - 1] - in.x_rad[0] < kTwoPi)) return bad(CHUTESIM_SDR_BAD_TABLE, x_field);
  out = StaticTable{};
  out.n = n;
  out.periodic = periodic;
  for (int i = 0; i < n; ++i) {
    out.x[static_cast<std::size_t>(i)] = in.x_rad[i];
    out.y[static_cast<std::size_t>(i)] = in.y[i];
  }
  out.finalize();
  return {};
}

BuildStatus vehicleModel(const VehicleData& v, VehicleModel& m) {
  if (!inRange(v.reference_area_m2, 0.0, 1e4, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.reference_area_m2");
  if (!inRange(v.reference_length_m, 0.0, 1e3, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.reference_length_m");
  if (!inRange(v.ixx_kgm2, 0.0, 1e12, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.ixx_kgm2");
  if (!inRange(v.iyy_kgm2, 0.0, 1e12, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.iyy_kgm2");
  if (!inRange(v.izz_kgm2, 0.0, 1e12, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.izz_kgm2");
  if (!inRange(v.drogue_drag_area_m2, 0.0, 1e5)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.drogue_drag_area_m2");
  for (const double a : v.drogue_attach_arm_m) {
    if (!inRange(a, -1e3, 1e3)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.drogue_attach_arm_m");
  }
  m.reference_area_m2 = v.reference_area_m2;
  m.reference_length_m = v.reference_length_m;
  m.ixx_kgm2 = v.ixx_kgm2;
  m.iyy_kgm2 = v.iyy_kgm2;
  m.izz_kgm2 = v.izz_kgm2;
  m.chute_drag_area_m2 = v.drogue_drag_area_m2;
  for (int i = 0; i < 3; ++i) m.attach_m[i] = v.drogue_attach_arm_m[i];
  // alpha may start anywhere (the table wraps); beta lies within +-90 deg; the total angle of attack within [0, 180] deg.
  BuildStatus s = copyTable(v.cm_alpha, true, -kTwoPi, 2.0 * kTwoPi, false, "vehicle.cm_alpha.x_rad",
                            "vehicle.cm_alpha.y", m.cm_alpha);
  if (s.ok()) s = copyTable(v.cn_beta, false, -kHalfPi, kHalfPi, false, "vehicle.cn_beta.x_rad", "vehicle.cn_beta.y", m.cn_beta);
  if (s.ok()) {
    s = copyTable(v.cmq_alpha_total, false, 0.0, kPi, true, "vehicle.cmq_alpha_total.x_rad",
                  "vehicle.cmq_alpha_total.y", m.cmq_alpha_total);
  }
  return s;
}

BuildStatus energyParams(const VehicleData& v, EnergyParams& e) {
  if (!inRange(v.alpha_trim_rad, 0.0, kTwoPi)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.alpha_trim_rad");
  if (!inRange(v.beta_trim_rad, -kHalfPi, kHalfPi)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.beta_trim_rad");
  if (!inRange(v.cm_alpha_per_rad, -1e3, 1e3)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.cm_alpha_per_rad");
  if (!inRange(v.cn_beta_per_rad, -1e3, 1e3)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "vehicle.cn_beta_per_rad");
  e.reference_area_m2 = v.reference_area_m2;
  e.reference_length_m = v.reference_length_m;
  e.cm_alpha_per_rad = v.cm_alpha_per_rad;
  e.cn_beta_per_rad = v.cn_beta_per_rad;
  e.alpha_trim_rad = v.alpha_trim_rad;
  e.beta_trim_rad = v.beta_trim_rad;
  e.iyy_kgm2 = v.iyy_kgm2;
  e.izz_kgm2 = v.izz_kgm2;
  return {};
}

template <class T, class... Args>
BuiltStrategy built(Args&&... args) {
  BuiltStrategy b;
  b.strategy.reset(new (std::nothrow) T(static_cast<Args&&>(args)...));
  if (!b.strategy) b.status = bad(CHUTESIM_SDR_NO_MEMORY, "");
  return b;
}

}  // namespace

BuildStatus baselineParams(const chutesim_sdr_settings& s, BaselineParams& out) {
  BuildStatus status = checkCommon(s);
  if (!status.ok()) return status;
  if (!inRange(s.trigger_pct, 0.0, 100.0)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.trigger_pct");
  out.trigger_pct = s.trigger_pct;
  out.period_s = 1.0 / s.rate_hz;
  return {};
}

BuildStatus modifiedParams(const chutesim_sdr_settings& s, ModifiedParams& out) {
  BaselineParams base;
  BuildStatus status = baselineParams(s, base);
  if (!status.ok()) return status;
  if (!inRange(s.pitch_band_pct, 0.0, 100.0)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.pitch_band_pct");
  if (s.pitch_rate_increasing != 0 && s.pitch_rate_increasing != 1) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.pitch_rate_increasing");
  }
  if (!inRange(s.fallback_after_s, 0.0, 1e6)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.fallback_after_s");
  out.trigger_pct = base.trigger_pct;
  out.pitch_band_pct = s.pitch_band_pct;
  out.direction = s.pitch_rate_increasing != 0 ? PitchDirection::kIncreasing : PitchDirection::kDecreasing;
  out.fallback_after_s = s.fallback_after_s;
  out.period_s = base.period_s;
  return {};
}

BuildStatus predictorParams(const VehicleData& v, const chutesim_sdr_settings& s, PredictorParams& out) {
  BuildStatus status = checkCommon(s);
  if (!status.ok()) return status;
  if (!inRange(s.predictor_step_s, 0.0, kMaxDuration_s, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.predictor_step_s");
  if (!inRange(s.predictor_march_step_s, 0.0, kMaxDuration_s, true)) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.predictor_march_step_s");
  }
  if (s.predictor_max_steps < 1 || s.predictor_max_steps > 1000000) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.predictor_max_steps");
  }
  PredictorParams& p = out;
  status = vehicleModel(v, p.vehicle);
  if (status.ok()) status = energyParams(v, p.energy);
  if (!status.ok()) return status;
  // The predictor flies the paper's model (eq. 7 as written): no damping table.
  p.vehicle.cmq_alpha_total = StaticTable{};
  p.latency_s = s.release_latency_s;
  p.step_s = s.predictor_step_s;
  p.max_steps = s.predictor_max_steps;
  p.march_step_s = s.predictor_march_step_s;
  p.period_s = 1.0 / s.rate_hz;
  return {};
}

BuildStatus robustParams(const VehicleData& v, const chutesim_sdr_settings& s, RobustParams& out) {
  BuildStatus status = checkCommon(s);
  if (!status.ok()) return status;
  if (!inRange(s.free_flight_horizon_s, 0.0, kMaxDuration_s, true)) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.free_flight_horizon_s");
  }
  if (!inRange(s.robust_ride_step_s, 0.0, kMaxDuration_s, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_ride_step_s");
  if (!inRange(s.robust_candidate_spacing_s, 0.0, kMaxDuration_s, true)) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_candidate_spacing_s");
  }
  if (!inRange(s.robust_free_step_s, 0.0, kMaxDuration_s, true)) return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_free_step_s");
  if (s.robust_max_candidates < 1 || s.robust_max_candidates > kMaxCandidates) {
    return bad(CHUTESIM_SDR_BAD_PARAMETER, "settings.robust_max_candidates");
  }
  RobustParams& p = out;
  status = vehicleModel(v, p.vehicle);
  if (!status.ok()) return status;
  p.latency_s = s.release_latency_s;
  p.ride_step_s = s.robust_ride_step_s;
  p.candidate_spacing_s = s.robust_candidate_spacing_s;
  p.free_flight_s = s.free_flight_horizon_s;
  p.free_step_s = s.robust_free_step_s;
  p.max_candidates = s.robust_max_candidates;
  p.period_s = 1.0 / s.rate_hz;
  return {};
}

BuiltStrategy makeStrategy(std::string_view name, const VehicleData& vehicle, const chutesim_sdr_settings& settings) {
  BuiltStrategy b;
  if (name == "time") {
    b.status = checkCommon(settings);
    return b.status.ok() ? built<TimeStrategy>() : std::move(b);
  }
  if (name == "baseline") {
    BaselineParams p;
    b.status = baselineParams(settings, p);
    return b.status.ok() ? built<BaselineStrategy>(p) : std::move(b);
  }
  if (name == "modified") {
    ModifiedParams p;
    b.status = modifiedParams(settings, p);
    return b.status.ok() ? built<ModifiedStrategy>(p) : std::move(b);
  }
  if (name == "predictor") {
    // The parameters are large (three tables): on the heap, like the strategy that keeps them.
    std::unique_ptr<PredictorParams> p(new (std::nothrow) PredictorParams);
    if (!p) return BuiltStrategy{nullptr, bad(CHUTESIM_SDR_NO_MEMORY, "")};
    b.status = predictorParams(vehicle, settings, *p);
    return b.status.ok() ? built<PredictorStrategy>(*p) : std::move(b);
  }
  if (name == "robust") {
    std::unique_ptr<RobustParams> p(new (std::nothrow) RobustParams);
    if (!p) return BuiltStrategy{nullptr, bad(CHUTESIM_SDR_NO_MEMORY, "")};
    b.status = robustParams(vehicle, settings, *p);
    return b.status.ok() ? built<RobustStrategy>(*p) : std::move(b);
  }
  b.status = bad(CHUTESIM_SDR_UNKNOWN_STRATEGY, "strategy");
  return b;
}

}  // namespace chutesim::sdr
