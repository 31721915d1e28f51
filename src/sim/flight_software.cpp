#include "sim/flight_software.h"

#include "sdr/strategies.h"

namespace chutesim {
namespace {

constexpr double kTableStepDeg = 0.5;

double latencyEstimate(const ScenarioSpec& s) {
  return s.release.latency_estimate_s >= 0 ? s.release.latency_estimate_s : s.sequence.release_latency_s;
}

}  // namespace

sdr::PredictorParams predictorParams(const Model& model) {
  const ScenarioSpec& s = model.scene;
  const DerivedQuantities& d = model.derived;
  sdr::PredictorParams p;
  sdr::VehicleModel& v = p.vehicle;
  v.reference_area_m2 = s.vehicle.aero.reference_area_m2;
  v.reference_length_m = s.vehicle.aero.reference_length_m;
  v.ixx_kgm2 = s.vehicle.inertia_kgm2(0, 0);
  v.iyy_kgm2 = s.vehicle.inertia_kgm2(1, 1);
  v.izz_kgm2 = s.vehicle.inertia_kgm2(2, 2);
  v.chute_drag_area_m2 = d.drogue_drag_area_m2;
  // The mean lever arm of the drogues that fly (derived with the hang angle, eq. 11).
  const Vec3& arm = d.attach_arm_m;
  v.attach_m[0] = arm.x();
  v.attach_m[1] = arm.y();
  v.attach_m[2] = arm.z();
  // Static tables about the CG at the window-opening Mach (paper II.A: Mach variation neglected).
  const int na = static_cast<int>(360.0 / kTableStepDeg);  // [0, 360): periodic
  v.cm_alpha.n = na;
  v.cm_alpha.periodic = true;
  for (int i = 0; i < na; ++i) {
    const double a = i * kTableStepDeg * kDegToRad;
    v.cm_alpha.x[static_cast<size_t>(i)] = a;
    v.cm_alpha.y[static_cast<size_t>(i)] = model.aero.cmAboutCg(a, d.mach);
  }
  const int nb = static_cast<int>(180.0 / kTableStepDeg) + 1;  // [-90, 90]
  v.cn_beta.n = nb;
  for (int i = 0; i < nb; ++i) {
    const double b = (-90.0 + i * kTableStepDeg) * kDegToRad;
    v.cn_beta.x[static_cast<size_t>(i)] = b;
    v.cn_beta.y[static_cast<size_t>(i)] = model.aero.cnAboutCg(b, d.mach);
  }
  v.cm_alpha.finalize();
  v.cn_beta.finalize();
  p.energy = model.energy;
  p.latency_s = latencyEstimate(s);
  p.step_s = s.release.predictor_step_s;
  p.max_steps = s.release.predictor_max_steps;
  p.period_s = 1.0 / s.release.rate_hz;
  return p;
}

sdr::RobustParams robustParams(const Model& model) {
  const ScenarioSpec& s = model.scene;
  const sdr::PredictorParams predictor = predictorParams(model);
  sdr::RobustParams p;
  p.vehicle = predictor.vehicle;
  // The nominal Cmq(alpha_total) the flight software carries: the truth's damping table (with its
  // factor at nominal, 1: a dispersed factor is what the vehicle flies, not what the software knows).
  sdr::StaticTable& cmq = p.vehicle.cmq_alpha_total;
  const int n = static_cast<int>(180.0 / kTableStepDeg) + 1;  // [0, 180] deg
  cmq.n = n;
  const double factor = s.vehicle.aero.cmq_factor;
  for (int i = 0; i < n; ++i) {
    const double a = i * kTableStepDeg * kDegToRad;
    cmq.x[static_cast<size_t>(i)] = a;
    cmq.y[static_cast<size_t>(i)] = factor != 0.0 ? model.aero.cmq(a) / factor : 0.0;
  }
  cmq.finalize();
  p.latency_s = predictor.latency_s;
  // The ride is marched in 0.15 s steps and read between them (ride_march.h): the scores then agree
  // with a 1 ms march within 0.008 deg for candidates up to 1 s ahead and 0.041 deg at 6.3 s
  // (src/sdr/README.md, REQ-ROB-4), far below navigation's resolution; the free flight keeps its
  // default, steps of at most 0.3 s with the minimum of the interpolant (within 0.006 deg).
  p.ride_step_s = 0.15;
  // About one free-flight half period (II.D, eq. 25 with no drogue): the first swing after release.
  p.free_flight_s = 0.5 * model.derived.period_free_alpha_s;
  p.period_s = predictor.period_s;
  return p;
}

std::unique_ptr<sdr::Strategy> makeStrategy(const Model& model, const std::string& name) {
  const ReleaseSpec& r = model.scene.release;
  const double period = 1.0 / r.rate_hz;
  if (name == "time") return std::make_unique<sdr::TimeStrategy>();
  if (name == "baseline") {
    sdr::BaselineParams p;
    p.trigger_pct = r.trigger_pct;
    p.period_s = period;
    return std::make_unique<sdr::BaselineStrategy>(p);
  }
  if (name == "modified") {
    sdr::ModifiedParams p;
    p.trigger_pct = r.trigger_pct;
    p.pitch_band_pct = r.pitch_band_pct;
    p.direction = r.pitch_direction == "increasing" ? sdr::PitchDirection::kIncreasing : sdr::PitchDirection::kDecreasing;
    p.fallback_after_s = r.fallback_after_s;
    p.period_s = period;
    return std::make_unique<sdr::ModifiedStrategy>(p);
  }
  if (name == "predictor") return std::make_unique<sdr::PredictorStrategy>(predictorParams(model));
  if (name == "robust") return std::make_unique<sdr::RobustStrategy>(robustParams(model));
  return nullptr;  // oracle
}

NavigationConfig navigationConfig(const ScenarioSpec& scene) {
  return NavigationConfig{.air_data_known = scene.navigation.mode == NavMode::kPerfect,
                          .position_error_m = scene.navigation.position_error_m,
                          .velocity_error_mps = scene.navigation.velocity_error_mps};
}

}  // namespace chutesim
