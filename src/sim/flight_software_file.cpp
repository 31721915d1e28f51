#include "sim/flight_software_file.h"

#include "chutesim/version.h"
#include "core/number_format.h"
#include "core/output_file.h"

namespace chutesim {
namespace {

void table(std::string& out, const char* name, const chutesim_sdr_table& t) {
  out += std::string("table ") + name + " " + std::to_string(t.points) + "\n";
  for (int i = 0; i < t.points; ++i) out += formatNumber(t.x_rad[i]) + " " + formatNumber(t.y[i]) + "\n";
}

void line(std::string& out, const char* name, double value) { out += std::string(name) + " " + formatNumber(value) + "\n"; }

}  // namespace

std::string flightSoftwareText(const FlightSoftwareData& data, const std::string& strategy) {
  const sdr::VehicleData& v = data.vehicle;
  const chutesim_sdr_settings& s = data.settings;
  std::string out = std::string("# chutesim ") + CHUTESIM_VERSION +
                    ": the flight software's parameters of this run (chutesim/sdr.h). SI units, angles in rad.\n";
  out += "strategy " + strategy + "\n";
  line(out, "vehicle.reference_area_m2", v.reference_area_m2);
  line(out, "vehicle.reference_length_m", v.reference_length_m);
  line(out, "vehicle.ixx_kgm2", v.ixx_kgm2);
  line(out, "vehicle.iyy_kgm2", v.iyy_kgm2);
  line(out, "vehicle.izz_kgm2", v.izz_kgm2);
  line(out, "vehicle.drogue_drag_area_m2", v.drogue_drag_area_m2);
  out += "vehicle.drogue_attach_arm_m " + formatNumber(v.drogue_attach_arm_m[0]) + " " +
         formatNumber(v.drogue_attach_arm_m[1]) + " " + formatNumber(v.drogue_attach_arm_m[2]) + "\n";
  line(out, "vehicle.alpha_trim_rad", v.alpha_trim_rad);
  line(out, "vehicle.beta_trim_rad", v.beta_trim_rad);
  line(out, "vehicle.cm_alpha_per_rad", v.cm_alpha_per_rad);
  line(out, "vehicle.cn_beta_per_rad", v.cn_beta_per_rad);
  line(out, "settings.rate_hz", s.rate_hz);
  line(out, "settings.release_latency_s", s.release_latency_s);
  line(out, "settings.trigger_pct", s.trigger_pct);
  line(out, "settings.pitch_band_pct", s.pitch_band_pct);
  line(out, "settings.pitch_rate_increasing", s.pitch_rate_increasing);
  line(out, "settings.fallback_after_s", s.fallback_after_s);
  line(out, "settings.predictor_step_s", s.predictor_step_s);
  line(out, "settings.predictor_max_steps", s.predictor_max_steps);
  line(out, "settings.predictor_march_step_s", s.predictor_march_step_s);
  line(out, "settings.free_flight_horizon_s", s.free_flight_horizon_s);
  line(out, "settings.robust_ride_step_s", s.robust_ride_step_s);
  line(out, "settings.robust_candidate_spacing_s", s.robust_candidate_spacing_s);
  line(out, "settings.robust_free_step_s", s.robust_free_step_s);
  line(out, "settings.robust_max_candidates", s.robust_max_candidates);
  table(out, "vehicle.cm_alpha", v.cm_alpha);
  table(out, "vehicle.cn_beta", v.cn_beta);
  table(out, "vehicle.cmq_alpha_total", v.cmq_alpha_total);
  return out;
}

void writeFlightSoftwareFile(const Model& model, const std::string& strategy, const std::string& path) {
  writeAtomically(path, flightSoftwareText(flightSoftwareData(model), strategy));
}

}  // namespace chutesim
