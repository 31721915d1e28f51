#include "sim/run_outputs.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/json_string.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "sim/csv_timeseries_writer.h"
#include "core/csv_field.h"
#include "sim/flight_software_file.h"

namespace chutesim {
namespace {

// A JSON number, by the one rule of core/json_string.h (NaN and infinities are null).
std::string (&num)(double) = jsonNumber;

}  // namespace

bool landingReported(const CaseResult& r, const Model& m) {
  return m.scene.sequence.end == RunEnd::kSplashdown || r.landed;
}

void writeEventsCsv(const CaseResult& r, const std::string& path) {
  std::ostringstream out;
  out << "t_s,event,subject,alt_m,detail\n";
  for (const Event& e : r.events) {
    out << formatNumber(e.t_s) << ',' << csvField(e.name) << ',' << csvField(e.subject) << ','
        << formatNumber(e.altitude_m) << ',' << csvField(e.detail) << '\n';
  }
  writeAtomically(path, out.str());
}

void writeContactsCsv(const CaseResult& r, const std::string& path) {
  std::ostringstream out;
  out << "riser,node,zone,t_start_s,t_end_s,x_m,y_m,z_m,peak_normal_N,slide_m,damage_J\n";
  for (const ContactInterval& c : r.contact_intervals) {
    out << csvField(c.riser) << ',' << c.node << ',' << csvField(c.zone) << ',' << formatNumber(c.start_s) << ','
        << formatNumber(c.end_s) << ',' << formatNumber(c.point_m.x()) << ',' << formatNumber(c.point_m.y()) << ','
        << formatNumber(c.point_m.z()) << ',' << formatNumber(c.peak_normal_N) << ',' << formatNumber(c.slide_m) << ','
        << formatNumber(c.damage_J) << '\n';
  }
  writeAtomically(path, out.str());
}

void writeOracleCsv(const OracleResult& oracle, const std::string& path) {
  std::ostringstream out;
  out << "offset_s,release_command_time_s,min_alpha_total_deg,apex_forward,outcome,best\n";
  for (size_t i = 0; i < oracle.trials.size(); ++i) {
    const OracleTrial& t = oracle.trials[i];
    out << formatNumber(t.offset_s) << ',' << formatNumber(t.release_command_time_s) << ','
        << formatNumber(t.min_alpha_total_deg) << ',' << (t.apex_forward ? 1 : 0) << ',' << outcomeName(t.outcome) << ','
        << (static_cast<int>(i) == oracle.best ? 1 : 0) << '\n';
  }
  writeAtomically(path, out.str());
}

std::string summaryJson(const CaseResult& r, const Model& m) {
  std::string j = "{\n";
  const auto field = [&](const std::string& key, const std::string& value, bool last = false) {
    j += "  " + jsonQuoted(key) + ": " + value + (last ? "\n" : ",\n");
  };
  field("scene", jsonQuoted(m.scene.path));
  {
    // What a later `render --from` needs of the vehicle (issue 18): its mesh as placed, and the
    // attitudes the HUD's dial marks (the hang under the drogues, the free-flight trim).
    const VehicleSpec& v = m.scene.vehicle;
    const MeshPlacement& p = v.mesh_placement;
    std::error_code ec;
    const std::string mesh = v.mesh.empty() ? "" : std::filesystem::absolute(v.mesh, ec).string();
    field("vehicle", "{\"mesh_file\": " + jsonQuoted(mesh) + ", \"mesh_unit_m\": " + num(p.unit_m) + ", \"mesh_scale\": " +
                         num(p.scale) + ", \"mesh_axes\": " + jsonQuoted(p.axes_text) + ", \"mesh_offset_m\": [" +
                         num(p.offset_m.x()) + ", " + num(p.offset_m.y()) + ", " + num(p.offset_m.z()) +
                         "], \"trim_alpha_deg\": " + num(m.derived.trim_alpha_deg) + ", \"hang_alpha_deg\": " +
                         (m.derived.drogues > 0 ? num(m.derived.hang_alpha_deg) : std::string("null")) + "}");
  }
  field("strategy", jsonQuoted(r.strategy));
  field("seed", std::to_string(r.seed));
  field("outcome", jsonQuoted(std::string(outcomeName(r.outcome))));
  field("diagnostic", jsonQuoted(r.diagnostic));
  field("steps", std::to_string(r.steps));
  field("step_s", num(m.scene.integration.step_s));
  field("end_time_s", num(r.end_time_s));
  field("window_open_time_s", num(r.window_open_time_s));
  field("window_open_altitude_m", num(r.window_open_altitude_m));
  field("release_command_time_s", num(r.release_command_time_s));
  field("release_reason", jsonQuoted(r.release_reason));
  field("sdr_rate_hz", num(m.scene.release.rate_hz));
  field("sdr_frames", std::to_string(r.sdr_frames));
  field("sdr_invalid_frames", std::to_string(r.sdr_invalid_frames));
  field("release_time_s", num(r.release_time_s));
  field("release_altitude_m", num(r.release_altitude_m));
  field("release_state", "{\"alpha_deg\": " + num(r.release_alpha_deg) + ", \"beta_deg\": " + num(r.release_beta_deg) +
                             ", \"alpha_total_deg\": " + num(r.release_alpha_total_deg) + ", \"p_dps\": " +
                             num(r.release_p_dps) + ", \"q_dps\": " + num(r.release_q_dps) + ", \"r_dps\": " +
                             num(r.release_r_dps) + ", \"qbar_Pa\": " + num(r.release_qbar_Pa) +
                             ", \"speed_mps\": " + num(r.release_speed_mps) + "}");
  field("energy_at_release_J", num(r.energy_at_release_J));
  field("min_alpha_total_deg", num(r.min_alpha_total_deg));
  field("min_alpha_total_time_s", num(r.min_alpha_total_time_s));
  field("apex_forward", r.apex_forward ? "true" : "false");
  field("bag_extraction_time_s", num(r.bag_extraction_time_s));
  field("alpha_at_bag_extraction_deg", num(r.alpha_at_bag_extraction_deg));
  field("beta_at_bag_extraction_deg", num(r.beta_at_bag_extraction_deg));
  field("main_inflation_start_s", num(r.main_inflation_start_s));
  field("main_inflation_reached", r.main_inflation_reached ? "true" : "false");
  field("free_flight_s", num(r.free_flight_s));
  // The landing keys: always with end = splashdown (null when the run did not land), and for any
  // run that landed.
  if (landingReported(r, m)) {
    const auto landed = [&](double v) { return r.landed ? num(v) : std::string("null"); };
    field("landed", r.landed ? "true" : "false");
    field("landing_time_s", landed(r.landing_time_s));
    field("landing_vertical_speed_mps", landed(r.landing_vertical_speed_mps));
    field("landing_horizontal_speed_mps", landed(r.landing_horizontal_speed_mps));
    field("landing_x_m", landed(r.landing_x_m));
    field("landing_y_m", landed(r.landing_y_m));
  }
  std::string peaks = "{";
  for (size_t i = 0; i < r.peak_tension.size(); ++i) {
    peaks += (i ? ", " : "") + jsonQuoted(r.peak_tension[i].name) + ": " + num(r.peak_tension[i].tension_N);
  }
  field("peak_riser_tension_N", peaks + "}");
  // The snatch and each stage's opening per riser, with the opening-load factor peak / (q CdS_stage).
  std::string loads = "{";
  for (size_t i = 0; i < r.peak_tension.size(); ++i) {
    const RiserPeak& p = r.peak_tension[i];
    loads += std::string(i ? "," : "") + "\n    " + jsonQuoted(p.name) + ": {\"snatch_N\": " + num(p.snatch.tension_N) +
             ", \"snatch_time_s\": " + num(p.snatch.time_s) + ", \"snatch_speed_mps\": " + num(p.snatch.speed_mps) +
             ", \"stages\": [";
    for (size_t k = 0; k < p.stages.size(); ++k) {
      const LoadPeak& s = p.stages[k];
      const double q_cds = s.qbar_Pa * s.drag_area_m2;
      loads += std::string(k ? ", " : "") + "{\"stage\": " + std::to_string(k + 1) + ", \"peak_N\": " + num(s.tension_N) +
               ", \"time_s\": " + num(s.time_s) + ", \"qbar_Pa\": " + num(s.qbar_Pa) + ", \"drag_area_m2\": " +
               num(s.drag_area_m2) + ", \"load_factor\": " + (q_cds > 0 && s.time_s >= 0 ? num(s.tension_N / q_cds) : "null") + "}";
    }
    loads += "]";
    if (!p.leg_peak_N.empty()) {  // a bridle's legs (issue 18), in the order of their <leg>s
      loads += ", \"legs_peak_N\": [";
      for (size_t k = 0; k < p.leg_peak_N.size(); ++k) loads += (k ? ", " : "") + num(p.leg_peak_N[k]);
      loads += "]";
    }
    loads += "}";
  }
  field("riser_loads", loads + (r.peak_tension.empty() ? "}" : "\n  }"));
  field("riser_contact", r.riserContact() ? "true" : "false");
  std::string zones = "[";
  for (const std::string& z : r.contactZones()) zones += (zones.size() > 1 ? ", " : "") + jsonQuoted(z);
  field("contact_zones", zones + "]");
  field("peak_contact_force_N", num(r.peakContactForce()));
  field("riser_damage_J", num(r.riserDamage()));
  std::string records = "[";
  for (const ContactRecord& c : r.contacts) {
    records += std::string(records.size() > 1 ? "," : "") + "\n    {\"riser\": " + jsonQuoted(c.riser) +
               ", \"zone\": " + jsonQuoted(c.zone) + ", \"first_contact_s\": " + num(c.first_contact_s) +
               ", \"contact_time_s\": " + num(c.contact_time_s) + ", \"peak_normal_N\": " + num(c.peak_normal_N) +
               ", \"peak_time_s\": " + num(c.peak_time_s) + ", \"slide_m\": " + num(c.slide_m) +
               ", \"damage_J\": " + num(c.damage_J) + ", \"loaded\": " + (c.loaded ? "true" : "false") + "}";
  }
  field("riser_contacts", records + (r.contacts.empty() ? "]" : "\n  ]"));
  field("wall_time_s", num(r.wall_time_s), true);
  return j + "}\n";
}

void writeSummaryJson(const CaseResult& r, const Model& m, const std::string& path) {
  writeAtomically(path, summaryJson(r, m));
}

void printSummaryTable(const CaseResult& r, const Model& m, std::ostream& out) {
  char line[160];
  const auto row = [&](const char* name, double value, const char* unit) {
    std::snprintf(line, sizeof line, "  %-34s %12.3f %s\n", name, value, unit);
    out << line;
  };
  out << "chutesim run: " << m.scene.path << "  strategy " << r.strategy << "  seed " << r.seed << "\n";
  out << "  release reason                     " << (r.release_reason.empty() ? "-" : r.release_reason) << "\n";
  out << "  outcome                            " << outcomeName(r.outcome)
      << (r.diagnostic.empty() ? "" : "  (" + r.diagnostic + ")") << "\n";
  row("window open", r.window_open_time_s, "s");
  row("release command", r.release_command_time_s, "s");
  row("release (physical)", r.release_time_s, "s");
  row("release altitude", r.release_altitude_m, "m");
  row("alpha / beta at release", r.release_alpha_deg, "deg");
  row("", r.release_beta_deg, "deg");
  row("energy at release (eq. 31)", r.energy_at_release_J, "J");
  row("bag extraction", r.bag_extraction_time_s, "s");
  row("alpha at bag extraction", r.alpha_at_bag_extraction_deg, "deg");
  row("beta at bag extraction", r.beta_at_bag_extraction_deg, "deg");
  row("main first-stage inflation", r.main_inflation_start_s, "s");
  row("free flight, release to main", r.free_flight_s, "s");
  row("min total AoA (eq. 32)", r.min_alpha_total_deg, "deg");
  out << "  apex forward (< 90 deg)            " << (r.apex_forward ? "YES" : "no") << "\n";
  if (landingReported(r, m)) {
    out << "  landed                             "
        << (r.landed ? "yes, at " + formatNumber(m.scene.sequence.surface_altitude_m) + " m" : std::string("no")) << "\n";
    if (r.landed) {
      row("landing", r.landing_time_s, "s");
      row("landing vertical speed (down)", r.landing_vertical_speed_mps, "m/s");
      row("landing horizontal speed", r.landing_horizontal_speed_mps, "m/s");
      row("landing point east / north", r.landing_x_m, "m");
      row("", r.landing_y_m, "m");
    }
  }
  for (const RiserPeak& p : r.peak_tension) {
    if (p.tension_N > 0) {
      std::snprintf(line, sizeof line, "  peak tension %-21s %12.1f N at %.3f s\n", p.name.c_str(), p.tension_N, p.time_s);
    } else {  // a failed or undeployed canopy: "0.0 N at 0.000 s" would read as a load at t = 0
      std::snprintf(line, sizeof line, "  peak tension %-21s %12s\n", p.name.c_str(), "never loaded");
    }
    out << line;
    if (p.snatch.time_s >= 0) {
      std::snprintf(line, sizeof line, "    snatch %27.1f N at %.3f s, opening at %.1f m/s\n", p.snatch.tension_N,
                    p.snatch.time_s, p.snatch.speed_mps);
      out << line;
    }
    for (size_t k = 0; k < p.leg_peak_N.size(); ++k) {
      std::snprintf(line, sizeof line, "    leg %zu peak %23.1f N\n", k + 1, p.leg_peak_N[k]);
      out << line;
    }
    for (size_t k = 0; k < p.stages.size(); ++k) {
      const LoadPeak& s = p.stages[k];
      if (s.time_s < 0 || s.qbar_Pa * s.drag_area_m2 <= 0) continue;
      std::snprintf(line, sizeof line, "    stage %zu opening %19.1f N at %.3f s, q %.0f Pa, CdS %.1f m^2, Cx %.2f\n", k + 1,
                    s.tension_N, s.time_s, s.qbar_Pa, s.drag_area_m2, s.tension_N / (s.qbar_Pa * s.drag_area_m2));
      out << line;
    }
  }
  if (m.capsule_contact) {
    std::string zones;
    for (const std::string& z : r.contactZones()) zones += (zones.empty() ? "" : ", ") + z;
    out << "  riser contact                      " << (r.riserContact() ? "YES: " + zones : std::string("no")) << "\n";
    for (const ContactRecord& c : r.contacts) {
      std::snprintf(line, sizeof line, "    %-12s %-18s %9.1f kN peak, %7.3f s, %6.3f m slid, %10.1f J%s\n",
                    c.riser.c_str(), c.zone.c_str(), c.peak_normal_N / 1000, c.contact_time_s, c.slide_m, c.damage_J,
                    c.loaded ? "" : "  (below the threshold)");
      out << line;
    }
  }
  std::snprintf(line, sizeof line, "  %lld steps of %.4f s, %.2f s wall, %.1fx real time\n", r.steps,
                m.scene.integration.step_s, r.wall_time_s, r.wall_time_s > 0 ? r.end_time_s / r.wall_time_s : 0.0);
  out << line;
}

CaseResult flyInto(const Model& model, RunOptions options, TimeseriesSink& sink) {
  options.sink = &sink;
  CaseResult result = Simulation(model, options).run();
  if (model.scene.release.strategy == "oracle") result.strategy = "oracle";
  return result;
}

CaseResult flyRecorded(const Model& model, RunOptions options, const std::string& dir, long* rows) {
  std::filesystem::create_directories(dir);
  CsvTimeseriesWriter series((std::filesystem::path(dir) / "timeseries.csv").string());
  CaseResult result = flyInto(model, options, series);
  series.close();
  writeEventsCsv(result, (std::filesystem::path(dir) / "events.csv").string());
  writeSummaryJson(result, model, (std::filesystem::path(dir) / "summary.json").string());
  if (model.capsule_contact) writeContactsCsv(result, (std::filesystem::path(dir) / "contacts.csv").string());
  writeFlightSoftwareFile(model, model.scene.release.strategy, (std::filesystem::path(dir) / "sdr_parameters.txt").string());
  if (rows) *rows = static_cast<long>(series.rows());
  return result;
}

}  // namespace chutesim
