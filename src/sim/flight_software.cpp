#include "sim/flight_software.h"

#include <stdexcept>

namespace chutesim {
namespace {

constexpr double kTableStepDeg = 0.5;

double latencyEstimate(const ScenarioSpec& s) {
  return s.release.latency_estimate_s >= 0 ? s.release.latency_estimate_s : s.sequence.release_latency_s;
}

chutesim_sdr_table table(const std::vector<double>& x, const std::vector<double>& y) {
  return chutesim_sdr_table{x.data(), y.data(), static_cast<int32_t>(x.size())};
}

// A model the flight software cannot take (a table or number out of the ranges the strategies
// assume) is a defect of the scene's vehicle that validation did not catch: say which field.
void require(const sdr::BuildStatus& status, const std::string& what) {
  if (!status.ok()) {
    throw std::invalid_argument("flight software (" + what + "): " + status.bad_field + ": " +
                                chutesim_sdr_status_name(status.status));
  }
}

}  // namespace

FlightSoftwareData flightSoftwareData(const Model& model) {
  const ScenarioSpec& s = model.scene;
  const DerivedQuantities& d = model.derived;
  FlightSoftwareData f;
  // Static tables about the CG at the window-opening Mach (paper II.A: Mach variation neglected).
  const int na = static_cast<int>(360.0 / kTableStepDeg);  // [0, 360): periodic
  for (int i = 0; i < na; ++i) {
    const double a = i * kTableStepDeg * kDegToRad;
    f.cm_alpha_x_rad.push_back(a);
    f.cm_alpha.push_back(model.aero.cmAboutCg(a, d.mach));
  }
  const int nb = static_cast<int>(180.0 / kTableStepDeg) + 1;  // [-90, 90]
  for (int i = 0; i < nb; ++i) {
    const double b = (-90.0 + i * kTableStepDeg) * kDegToRad;
    f.cn_beta_x_rad.push_back(b);
    f.cn_beta.push_back(model.aero.cnAboutCg(b, d.mach));
  }
  const int nq = static_cast<int>(180.0 / kTableStepDeg) + 1;  // [0, 180] deg
  const double factor = s.vehicle.aero.cmq_factor;
  for (int i = 0; i < nq; ++i) {
    const double a = i * kTableStepDeg * kDegToRad;
    f.cmq_x_rad.push_back(a);
    f.cmq.push_back(factor != 0.0 ? model.aero.cmq(a, d.mach) / factor : 0.0);  // at the window Mach, as Cm and Cn
  }
  sdr::VehicleData& v = f.vehicle;
  v.reference_area_m2 = s.vehicle.aero.reference_area_m2;
  v.reference_length_m = s.vehicle.aero.reference_length_m;
  v.ixx_kgm2 = s.vehicle.inertia_kgm2(0, 0);
  v.iyy_kgm2 = s.vehicle.inertia_kgm2(1, 1);
  v.izz_kgm2 = s.vehicle.inertia_kgm2(2, 2);
  v.drogue_drag_area_m2 = d.drogue_drag_area_m2;
  // The mean lever arm of the drogues that fly (derived with the hang angle, eq. 11).
  for (int i = 0; i < 3; ++i) v.drogue_attach_arm_m[i] = d.attach_arm_m[i];
  v.cm_alpha = table(f.cm_alpha_x_rad, f.cm_alpha);
  v.cn_beta = table(f.cn_beta_x_rad, f.cn_beta);
  v.cmq_alpha_total = table(f.cmq_x_rad, f.cmq);
  v.alpha_trim_rad = model.energy.alpha_trim_rad;
  v.beta_trim_rad = model.energy.beta_trim_rad;
  v.cm_alpha_per_rad = model.energy.cm_alpha_per_rad;
  v.cn_beta_per_rad = model.energy.cn_beta_per_rad;

  chutesim_sdr_settings& r = f.settings;
  const ReleaseSpec& release = s.release;
  r.rate_hz = release.rate_hz;
  r.release_latency_s = latencyEstimate(s);
  r.trigger_pct = release.trigger_pct;
  r.pitch_band_pct = release.pitch_band_pct;
  r.pitch_rate_increasing = release.pitch_direction == "increasing" ? 1 : 0;
  r.fallback_after_s = release.fallback_after_s;
  r.predictor_step_s = release.predictor_step_s;
  r.predictor_max_steps = release.predictor_max_steps;
  r.predictor_march_step_s = release.predictor_march_step_s;
  // About one free-flight half period (II.D, eq. 25 with no drogue): the first swing after release.
  r.free_flight_horizon_s = 0.5 * d.period_free_alpha_s;
  // The ride is marched in 0.15 s steps and read between them (ride_march.h): the scores then agree
  // with a 1 ms march within 0.008 deg for candidates up to 1 s ahead and 0.041 deg at 6.3 s
  // (src/sdr/README.md, REQ-ROB-4), far below navigation's resolution; the free flight keeps its
  // default, steps of at most 0.3 s with the minimum of the interpolant (within 0.006 deg).
  r.robust_ride_step_s = 0.15;
  return f;
}

sdr::PredictorParams predictorParams(const Model& model) {
  const FlightSoftwareData f = flightSoftwareData(model);
  sdr::PredictorParams p;
  require(sdr::predictorParams(f.vehicle, f.settings, p), "predictor");
  return p;
}

sdr::RobustParams robustParams(const Model& model) {
  const FlightSoftwareData f = flightSoftwareData(model);
  sdr::RobustParams p;
  require(sdr::robustParams(f.vehicle, f.settings, p), "robust");
  return p;
}

std::unique_ptr<sdr::Strategy> makeStrategy(const Model& model, const std::string& name) {
  if (name == "oracle") return nullptr;
  const FlightSoftwareData f = flightSoftwareData(model);
  sdr::BuiltStrategy built = sdr::makeStrategy(name, f.vehicle, f.settings);
  require(built.status, name);
  return std::move(built.strategy);
}

NavigationConfig navigationConfig(const ScenarioSpec& scene) {
  return NavigationConfig{.air_data_known = scene.navigation.mode == NavMode::kPerfect,
                          .position_error_m = scene.navigation.position_error_m,
                          .velocity_error_mps = scene.navigation.velocity_error_mps};
}

}  // namespace chutesim
