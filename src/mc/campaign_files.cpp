#include "mc/campaign_files.h"

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "core/input_error.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "core/csv_field.h"
#include "core/units.h"
#include "scene/dispersion_spec.h"

namespace chutesim::mc {
std::vector<std::string> riserLabels(const ScenarioSpec& scene) {
  std::vector<std::string> out;
  for (const ParachuteSpec& p : scene.parachutes) {
    for (size_t i = 0; i < p.attach_m.size(); ++i) out.push_back(p.name + "_" + std::to_string(i + 1));
  }
  return out;
}

InputColumn inputColumn(const std::string& path) {
  const std::optional<DispersionPathMatch> match = matchDispersionPath(path);
  if (!match) throw std::logic_error("cases.csv: no dispersion path " + path);
  const std::string_view unit = match->rule->value.default_unit;
  const std::string token = columnUnit(unit);
  const std::optional<UnitInfo> info = lookupUnit(unit == "1" ? std::string_view() : unit);
  return InputColumn{token.empty() ? path : path + "_" + token, info ? 1.0 / info->toSi : 1.0};
}

std::string casesHeader(const ScenarioSpec& scene, const std::vector<std::string>& riser_labels) {
  std::string h = "case,strategy,seed_key";
  for (const DispersionSpec& d : scene.dispersions) h.append(",").append(inputColumn(d.path).name);
  h += ",outcome,release_reason,window_open_time_s,release_command_time_s,release_time_s,min_alpha_total_deg,"
       "apex_forward,alpha_at_bag_extraction_deg,beta_at_bag_extraction_deg,energy_at_release_J,free_flight_s";
  for (const std::string& l : riser_labels) h.append(",peak_T_").append(l).append("_N");
  const CaseColumns columns = caseColumns(scene);
  if (columns.contact) h += ",riser_contact,contact_zones,peak_contact_force_N,riser_damage_J";
  if (columns.landing) {
    h += ",landing_time_s,landing_vertical_speed_mps,landing_horizontal_speed_mps,landing_x_m,landing_y_m";
  }
  h += ",sdr_window_frames,sdr_rss_frames,sdr_pitch_frames,sdr_both_frames,sdr_first_both_s";
  h += ",wall_time_s";
  return h;
}

bool hasContactColumns(const ScenarioSpec& scene) {
  for (const ParachuteSpec& p : scene.parachutes) {
    if (p.riser.line) return true;
  }
  return false;
}

bool hasLandingColumns(const ScenarioSpec& scene) { return scene.sequence.end == RunEnd::kSplashdown; }

CaseColumns caseColumns(const ScenarioSpec& scene) { return CaseColumns{hasContactColumns(scene), hasLandingColumns(scene)}; }

std::string casesRow(long case_index, const std::string& strategy, std::uint64_t seed_key,
                     const std::vector<DrawnValue>& drawn, const CaseResult& r,
                     const std::vector<std::string>& riser_labels, double wall_time_s, CaseColumns columns) {
  std::string row;
  const auto field = [&row](std::string_view text) {
    if (!row.empty()) row.push_back(',');
    row.append(text);
  };
  const auto number = [&field](double v) { field(formatNumber(v)); };
  field(std::to_string(case_index));
  field(strategy);
  field(std::to_string(seed_key));
  for (const DrawnValue& v : drawn) number(v.value * inputColumn(v.path).per_si);
  field(outcomeName(r.outcome));
  field(r.release_reason.empty() ? std::string_view("-") : std::string_view(r.release_reason));
  for (double v : {r.window_open_time_s, r.release_command_time_s, r.release_time_s, r.min_alpha_total_deg}) number(v);
  field(r.apex_forward ? "1" : "0");
  for (double v : {r.alpha_at_bag_extraction_deg, r.beta_at_bag_extraction_deg, r.energy_at_release_J, r.free_flight_s}) {
    number(v);
  }
  for (const std::string& l : riser_labels) {
    double peak = 0;
    for (const RiserPeak& p : r.peak_tension) {
      if (p.name == l) peak = p.tension_N;
    }
    number(peak);
  }
  if (columns.contact) {
    field(r.riserContact() ? "1" : "0");
    std::string zones;
    for (const std::string& z : r.contactZones()) zones.append(zones.empty() ? "" : ";").append(z);
    field(zones);
    number(r.peakContactForce());
    number(r.riserDamage());
  }
  if (columns.landing) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double v : {r.landing_time_s, r.landing_vertical_speed_mps, r.landing_horizontal_speed_mps, r.landing_x_m,
                     r.landing_y_m}) {
      number(r.landed ? v : nan);
    }
  }
  for (long long n : {r.sdr_window_frames, r.sdr_rss_frames, r.sdr_pitch_frames, r.sdr_both_frames}) {
    field(std::to_string(n));
  }
  number(r.sdr_first_both_s);
  number(wall_time_s);
  return row;
}

std::string failureRow(long case_index, const std::string& strategy, std::uint64_t seed_key, const std::string& why) {
  std::string row = std::to_string(case_index);
  row.append(",").append(strategy).append(",").append(std::to_string(seed_key)).append(",").append(csvQuotedLine(why));
  return row;
}

std::set<std::pair<long, std::string>> finishedRows(const std::string& path, const std::string& header,
                                                  long first_count, const RowCheck& check_row) {
  CsvReader in(path, "file to resume");
  if (!in.next()) throw std::runtime_error(path + ": empty; run without --resume");
  if (in.line() != header) throw std::runtime_error(path + ": header differs from this campaign's (another scene or dispersions?)");
  in.takeHeader();
  std::uintmax_t whole = in.line().size() + 1;  // bytes of the header and the finished rows
  std::set<std::pair<long, std::string>> done;
  while (in.next()) {
    // A row is finished only with its newline: a torn tail left by a kill -9 mid-write is cut off.
    if (in.torn()) break;
    if (in.size() != in.header().size()) {
      throw InputError(fileLocation(path, static_cast<int>(in.lineNumber())),
                       std::to_string(in.size()) + " fields, the header has " + std::to_string(in.header().size()));
    }
    const long first = static_cast<long>(in.integer(0, 0, first_count - 1));
    if (check_row) check_row(in);
    if (!done.insert({first, in.field(1)}).second) {
      throw InputError(in.at(0), "row " + std::to_string(first) + " " + quotedInput(in.field(1)) + " appears twice");
    }
    whole += in.line().size() + 1;
  }
  if (std::filesystem::file_size(path) != whole) std::filesystem::resize_file(path, whole);
  return done;
}

void checkShardRow(const CsvReader& row, long long case_index, int shard_index, int shard_count) {
  if (case_index % shard_count == shard_index) return;
  throw InputError(row.at(0), "case " + std::to_string(case_index) + " is not of shard " + std::to_string(shard_index) +
                                  "/" + std::to_string(shard_count));
}

void keepFinishedRows(const std::string& path, const std::string& header, const std::string& what,
                      const std::set<std::pair<long, std::string>>& done) {
  std::string kept = header + "\n";
  if (std::filesystem::exists(path)) {
    CsvReader in(path, what);
    in.next();  // the header
    while (in.next()) {
      if (in.torn()) break;  // an interrupted write: the row is not kept
      const long first = static_cast<long>(in.integer(0, 0, std::numeric_limits<long>::max()));
      if (done.count({first, in.field(1)})) kept += in.line() + "\n";
    }
  }
  writeAtomically(path, kept);
}

std::vector<CaseMin> completedMins(const std::string& cases_csv) {
  CsvReader in(cases_csv, "cases file");
  if (!in.next()) throw std::runtime_error("cannot read " + cases_csv + " (or it is empty)");
  in.takeHeader();
  const size_t c_case = in.columnOf("case"), c_strategy = in.columnOf("strategy"), c_outcome = in.columnOf("outcome");
  const size_t c_min = in.columnOf("min_alpha_total_deg");
  std::vector<CaseMin> out;
  while (in.next()) {
    if (in.torn() || in.size() != in.header().size() || in.field(c_outcome) != "completed") continue;  // a torn tail, a failed case
    out.push_back(CaseMin{static_cast<long>(in.integer(c_case, 0, std::numeric_limits<long>::max())), in.field(c_strategy),
                          in.number(c_min)});
  }
  return out;
}

}  // namespace chutesim::mc
