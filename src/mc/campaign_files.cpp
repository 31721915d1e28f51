#include "mc/campaign_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "core/number_format.h"
#include "core/output_file.h"

namespace chutesim::mc {
namespace {

std::string quotedField(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

}  // namespace

std::vector<std::string> riserLabels(const ScenarioSpec& scene) {
  std::vector<std::string> out;
  for (const ParachuteSpec& p : scene.parachutes) {
    for (size_t i = 0; i < p.attach_m.size(); ++i) out.push_back(p.name + "_" + std::to_string(i + 1));
  }
  return out;
}

std::string casesHeader(const ScenarioSpec& scene, const std::vector<std::string>& riser_labels) {
  std::string h = "case,strategy,seed_key";
  for (const DispersionSpec& d : scene.dispersions) h.append(",").append(d.path);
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
  for (const DrawnValue& v : drawn) number(v.value);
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
  row.append(",").append(strategy).append(",").append(std::to_string(seed_key)).append(",").append(quotedField(why));
  return row;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

std::set<std::pair<long, std::string>> finishedRows(const std::string& path, const std::string& header) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // A row is finished only with its newline: cut a torn tail left by a kill -9 mid-write.
  const size_t last_newline = text.rfind('\n');
  const size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (keep != text.size()) std::filesystem::resize_file(path, keep);
  text.resize(keep);
  std::set<std::pair<long, std::string>> done;
  size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (first) {
      if (line != header) throw std::runtime_error(path + ": header differs from this campaign's (another scene or dispersions?)");
      first = false;
      continue;
    }
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() < 2) continue;
    done.insert({std::stol(f[0]), f[1]});
  }
  if (first) throw std::runtime_error(path + ": empty; run without --resume");
  return done;
}

void keepFinishedFailures(const std::string& path, const std::set<std::pair<long, std::string>>& done) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string kept = std::string(kFailuresHeader) + "\n";
  size_t pos = text.find('\n');  // past the header
  while (pos != std::string::npos && pos + 1 < text.size()) {
    const size_t start = pos + 1;
    pos = text.find('\n', start);
    if (pos == std::string::npos) break;  // a torn tail: no newline
    const std::string line = text.substr(start, pos - start);
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() < 2 || f[0].empty() || f[0].find_first_not_of("0123456789") != std::string::npos) continue;
    if (done.count({std::stol(f[0]), f[1]})) kept += line + "\n";
  }
  writeAtomically(path, kept);
}

std::vector<CaseMin> completedMins(const std::string& cases_csv) {
  std::ifstream in(cases_csv, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("cannot read " + cases_csv + " (or it is empty)");
  const std::vector<std::string> header = splitCsv(line);
  const auto column = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error(cases_csv + ": no column " + name);
  };
  const size_t c_case = column("case"), c_strategy = column("strategy"), c_outcome = column("outcome");
  const size_t c_min = column("min_alpha_total_deg");
  std::vector<CaseMin> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() != header.size() || f[c_outcome] != "completed") continue;  // a torn tail, or a failed case
    out.push_back(CaseMin{std::stol(f[c_case]), f[c_strategy], std::stod(f[c_min])});
  }
  return out;
}

}  // namespace chutesim::mc
