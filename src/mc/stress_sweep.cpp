#include "mc/stress_sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/input_error.h"
#include "core/json_file.h"
#include "core/json_string.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/units.h"
#include "mc/campaign.h"
#include "mc/campaign_files.h"
#include "mc/campaign_manifest.h"
#include "mc/dispersion.h"
#include "mc/worker_pool.h"
#include "scene/scene_digest.h"
#include "sim/model.h"
#include "sim/simulation.h"
#include "sim/surface_map.h"
#include "core/csv_field.h"

namespace chutesim::mc {
namespace {

namespace fs = std::filesystem;

constexpr long kMaxGridPoints = 100000;

double parseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  return v;
}

std::string joined(const std::vector<std::string>& items, char sep) {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out.push_back(sep);
    out.append(s);
  }
  return out;
}

// The sweep as stress.json holds it. As a campaign's, its identity is content (mc/campaign_manifest.h):
// the digests of the scene and the files it reads, the program, the grid, the cases and the seed; a
// resume must find all but the scene's path the same.
std::string manifestJson(const ScenarioSpec& nominal, const StressOptions& o, const Model& model) {
  std::string j = "{\n  \"program\": " + jsonQuoted(programVersion()) + ",\n";
  j += "  \"scene\": " + jsonQuoted(fs::absolute(nominal.path).lexically_normal().string()) + ",\n  \"inputs\": {";
  const auto inputs = sceneInputDigests(nominal);
  for (size_t i = 0; i < inputs.size(); ++i) j += (i ? ", " : "") + jsonQuoted(inputs[i].first) + ": " + jsonQuoted(inputs[i].second);
  j += "},\n";
  j += "  \"event\": " + jsonQuoted(o.event) + ",\n  \"grid\": [";
  for (size_t a = 0; a < o.grid.size(); ++a) {
    j += std::string(a ? ", " : "") + "{\"name\": " + jsonQuoted(o.grid[a].name) + ", \"values\": [";
    for (size_t v = 0; v < o.grid[a].values.size(); ++v) j += (v ? ", " : "") + jsonNumber(o.grid[a].values[v]);
    j += "]}";
  }
  j += "],\n  \"cases_per_point\": " + std::to_string(o.cases_per_point) + ",\n  \"seed\": " + std::to_string(o.seed) + ",\n";
  // The riser lines, labelled as the simulation labels its canopies (name_1, name_2, ...).
  std::vector<std::string> risers;
  for (const ParachuteSpec& p : nominal.parachutes) {
    if (!p.riser.line) continue;
    for (size_t i = 0; i < p.attach_m.size(); ++i) risers.push_back(jsonQuoted(p.name + "_" + std::to_string(i + 1)));
  }
  j += "  \"risers\": [" + joined(risers, ',') + "],\n";
  const SurfaceMap map = surfaceMap(model);
  j += "  \"surface\": {\"meridian_max_m\": " + jsonNumber(map.meridian_max_m) + ",\n    \"bands\": [";
  for (size_t b = 0; b < map.bands.size(); ++b) {
    j += std::string(b ? ", " : "") + "{\"zone\": " + jsonQuoted(map.bands[b].zone) + ", \"from_m\": " +
         jsonNumber(map.bands[b].from_m) + ", \"to_m\": " + jsonNumber(map.bands[b].to_m) + "}";
  }
  j += "],\n    \"features\": [";
  for (size_t f = 0; f < map.features.size(); ++f) {
    const SurfaceMap::Feature& x = map.features[f];
    j += std::string(f ? ", " : "") + "{\"zone\": " + jsonQuoted(x.zone) + ", \"azimuth_deg\": " +
         jsonNumber(x.centre.azimuth_deg) + ", \"meridian_m\": " + jsonNumber(x.centre.meridian_m) +
         ", \"half_width_deg\": " + jsonNumber(x.half_width_deg) + ", \"half_height_m\": " + jsonNumber(x.half_height_m) + "}";
  }
  j += "]}\n}\n";
  return j;
}

// "" when two stress.json objects are of one sweep, else the first key that differs: the scene's
// path may (the same scene from another folder), nothing else may.
std::string sweepDifference(const Json& held, const Json& wanted) {
  for (const auto& [key, value] : wanted.items()) {
    if (key == "scene") continue;
    if (!held.contains(key)) return "it has no \"" + key + "\"";
    if (held[key] == value) continue;
    if (key == "inputs") {
      for (const auto& [what, digest] : value.items()) {
        if (!held[key].contains(what) || held[key][what] != digest) return "the content of the " + what + " differs";
      }
    }
    return "its \"" + key + "\" differs";
  }
  return held.size() == wanted.size() ? "" : "it holds keys this sweep has not";
}

std::string runsHeader(const StressOptions& o) {
  std::string h = "point,case";
  for (const GridAxis& a : o.grid) h += "," + a.name;
  return h + ",outcome,min_alpha_total_deg,riser_contact,contact_zones,peak_contact_force_N,riser_damage_J,steps,diagnostic";
}
constexpr const char* kContactsHeader =
    "point,case,riser,node,zone,t_start_s,t_end_s,x_m,y_m,z_m,azimuth_deg,meridian_m,peak_normal_N,slide_m,damage_J";

std::string runsRow(long point, long c, const std::vector<double>& values, const CaseResult& r) {
  std::string row = std::to_string(point) + "," + std::to_string(c);
  for (double v : values) row += "," + formatNumber(v);
  row += "," + std::string(outcomeName(r.outcome)) + "," + formatNumber(r.min_alpha_total_deg) + "," +
         (r.riserContact() ? "1" : "0") + "," + joined(r.contactZones(), ';') + "," + formatNumber(r.peakContactForce()) +
         "," + formatNumber(r.riserDamage()) + "," + std::to_string(r.steps) + "," + csvQuotedLine(r.diagnostic);
  return row;
}

std::string contactRows(long point, long c, const CaseResult& r, const Model& model) {
  std::string out;
  for (const ContactInterval& iv : r.contact_intervals) {
    const SurfacePoint at = unwrapSurfacePoint(model, iv.point_m);
    std::ostringstream row;
    row << point << ',' << c << ',' << iv.riser << ',' << iv.node << ',' << iv.zone;
    for (double v : {iv.start_s, iv.end_s, iv.point_m.x(), iv.point_m.y(), iv.point_m.z(), at.azimuth_deg, at.meridian_m,
                     iv.peak_normal_N, iv.slide_m, iv.damage_J}) {
      row << ',' << formatNumber(v);
    }
    row << '\n';
    out += row.str();
  }
  return out;
}

// The scene's <impose> (if any) with the grid point's values over it, at the sweep's event.
ImposeSpec imposed(const ScenarioSpec& scene, const StressOptions& o, const std::vector<double>& values) {
  ImposeSpec s = scene.impose.value_or(ImposeSpec{});
  s.event = o.event;
  for (size_t a = 0; a < o.grid.size(); ++a) {
    const std::string& n = o.grid[a].name;
    const double v = values[a];
    if (n == "alpha_deg") s.alpha_rad = v * kDegToRad;
    if (n == "beta_deg") s.beta_rad = v * kDegToRad;
    if (n == "p_dps") s.rates_radps.x() = v * kDegToRad;
    if (n == "q_dps") s.rates_radps.y() = v * kDegToRad;
    if (n == "r_dps") s.rates_radps.z() = v * kDegToRad;
  }
  return s;
}

// grid.csv from runs.csv: per point, its cases, failures, cases with contact, the largest peak
// contact force and total damage over its cases, and the zones touched.
void writeGridCsv(const StressOptions& o, const std::string& runs_path, const std::string& grid_path) {
  struct Point {
    long cases = 0, failed = 0, contact = 0;
    double peak = 0, damage = 0;
    std::vector<std::string> zones;
  };
  const long point_count = gridPointCount(o.grid);
  std::vector<Point> points(static_cast<size_t>(point_count));  // sized by the options, not the file
  CsvReader in(runs_path, "runs file");
  in.next();
  in.takeHeader();
  const size_t k = 2 + o.grid.size();  // first result column
  while (in.next()) {
    if (in.torn()) break;
    if (in.size() < k + 6) throw InputError(in.at(in.size()), "a row of " + std::to_string(in.size()) + " fields");
    Point& p = points[static_cast<size_t>(in.integer(0, 0, point_count - 1))];
    ++p.cases;
    if (in.field(k) == "numeric_fault") {
      ++p.failed;
      continue;
    }
    if (in.field(k + 2) == "1") ++p.contact;
    std::stringstream zones(in.field(k + 3));
    for (std::string z; std::getline(zones, z, ';');) {
      if (!z.empty() && std::find(p.zones.begin(), p.zones.end(), z) == p.zones.end()) p.zones.push_back(z);
    }
    p.peak = std::max(p.peak, in.number(k + 4));
    p.damage = std::max(p.damage, in.number(k + 5));
  }
  std::ostringstream out;
  out << "point";
  for (const GridAxis& a : o.grid) out << ',' << a.name;
  out << ",cases,failed_cases,contact_cases,peak_contact_force_N,riser_damage_J,contact_zones\n";
  for (long i = 0; i < gridPointCount(o.grid); ++i) {
    const Point& p = points[static_cast<size_t>(i)];
    out << i;
    for (double v : gridPoint(o.grid, i)) out << ',' << formatNumber(v);
    const bool all_failed = p.cases > 0 && p.failed == p.cases;
    out << ',' << p.cases << ',' << p.failed << ',' << p.contact << ',' << (all_failed ? "nan" : formatNumber(p.peak)) << ','
        << (all_failed ? "nan" : formatNumber(p.damage)) << ',' << joined(p.zones, ';') << '\n';
  }
  writeAtomically(grid_path, out.str());
}

}  // namespace

const std::vector<std::string>& gridParameters() {
  static const std::vector<std::string> names = {"alpha_deg", "beta_deg", "p_dps", "q_dps", "r_dps"};
  return names;
}

GridAxis parseGridAxis(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--grid " + text + ": expected NAME=lo:hi:step or NAME=v1,v2,...");
  GridAxis axis;
  axis.name = text.substr(0, eq);
  const std::vector<std::string>& known = gridParameters();
  if (std::find(known.begin(), known.end(), axis.name) == known.end()) {
    throw std::invalid_argument("--grid " + text + ": unknown parameter '" + axis.name + "' (known: " + joined(known, ',') + ")");
  }
  const std::string spec = text.substr(eq + 1);
  const std::string what = "--grid " + text;
  if (spec.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(spec);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3) throw std::invalid_argument(what + ": a range is lo:hi:step");
    const double lo = parseNumber(parts[0], what), hi = parseNumber(parts[1], what), step = parseNumber(parts[2], what);
    if (!(step > 0) || hi < lo) throw std::invalid_argument(what + ": a range needs lo <= hi and a positive step");
    const double count = std::floor((hi - lo) / step + 1e-9) + 1;
    if (count > kMaxGridPoints) throw std::invalid_argument(what + ": more than " + std::to_string(kMaxGridPoints) + " values");
    for (long i = 0; i < static_cast<long>(count); ++i) axis.values.push_back(lo + static_cast<double>(i) * step);
  } else {
    std::stringstream ss(spec);
    for (std::string p; std::getline(ss, p, ',');) axis.values.push_back(parseNumber(p, what));
  }
  if (axis.values.empty()) throw std::invalid_argument(what + ": no values");
  return axis;
}

// Saturates above kMaxGridPoints (so that a command line of many long axes cannot overflow it).
long gridPointCount(const std::vector<GridAxis>& grid) {
  long n = 1;
  for (const GridAxis& a : grid) n = std::min(n * static_cast<long>(a.values.size()), kMaxGridPoints + 1);
  return n;
}

std::vector<double> gridPoint(const std::vector<GridAxis>& grid, long point) {
  std::vector<double> v;
  for (const GridAxis& a : grid) {
    const long n = static_cast<long>(a.values.size());
    v.push_back(a.values[static_cast<size_t>(point % n)]);
    point /= n;
  }
  return v;
}

StressReport runStress(const ScenarioSpec& nominal, const StressOptions& o, const std::function<void(long, long)>& progress) {
  if (o.grid.empty()) throw std::invalid_argument("stress: give at least one --grid");
  std::set<std::string> names;
  for (const GridAxis& a : o.grid) {
    if (!names.insert(a.name).second) throw std::invalid_argument("stress: --grid " + a.name + " given twice");
  }
  if (!isImposableEvent(o.event)) throw std::invalid_argument("stress: no event '" + o.event + "' (start, drogue_mortar, drogue_line_stretch, release, bag_extraction, main_line_stretch)");
  if (o.cases_per_point < 1) throw std::invalid_argument("stress: --cases must be at least 1");
  if (gridPointCount(o.grid) > kMaxGridPoints / o.cases_per_point) throw std::invalid_argument("stress: more than " + std::to_string(kMaxGridPoints) + " runs");
  const Model nominal_model = buildModel(nominal);
  if (!nominal_model.hasRiserLines()) {
    throw std::invalid_argument(nominal.path + ": no riser is a <line>: nothing can touch the capsule (see scenes/stress/)");
  }
  StressReport report;
  report.points = gridPointCount(o.grid);
  report.runs = report.points * o.cases_per_point;

  fs::create_directories(o.out_dir);
  const std::string manifest_path = (fs::path(o.out_dir) / "stress.json").string();
  const std::string runs_path = (fs::path(o.out_dir) / "runs.csv").string();
  const std::string contacts_path = (fs::path(o.out_dir) / "contacts.csv").string();
  const std::string manifest = manifestJson(nominal, o, nominal_model);
  const std::string header = runsHeader(o);
  std::set<std::pair<long, std::string>> done;
  if (o.resume && fs::exists(runs_path)) {
    const std::string differs = sweepDifference(readJsonFile(manifest_path, "sweep file"), parseJsonText(manifest, manifest_path));
    if (!differs.empty()) throw std::runtime_error("--resume: " + o.out_dir + " holds another sweep (" + differs + ")");
    done = finishedRows(runs_path, header, report.points, [&o](const CsvReader& row) { row.integer(1, 0, o.cases_per_point - 1); });
    // A kill between a run's contacts and its row in runs.csv would otherwise leave them twice.
    keepFinishedRows(contacts_path, kContactsHeader, "contacts file", done);
    report.runs_resumed = static_cast<long>(done.size());
  } else {
    writeAtomically(manifest_path, manifest);
    writeAtomically(runs_path, header + "\n");
    writeAtomically(contacts_path, std::string(kContactsHeader) + "\n");
  }
  OutputFile runs(runs_path, OutputFile::Mode::kAppend);
  OutputFile contacts(contacts_path, OutputFile::Mode::kAppend);

  std::mutex io;
  std::atomic<long> next{0};
  long finished = report.runs_resumed;
  const auto worker = [&](const std::atomic<bool>& stop) {
    for (long k = next++; k < report.runs && !stop; k = next++) {
      const long point = k / o.cases_per_point, c = k % o.cases_per_point;
      if (done.count({point, std::to_string(c)})) continue;
      const std::vector<double> values = gridPoint(o.grid, point);
      CaseResult r;
      std::string contact_text;
      try {
        const ScenarioSpec dispersed = nominal.dispersions.empty() ? nominal : disperse(nominal, o.seed, static_cast<std::uint64_t>(c), nullptr);
        const Model model = buildModel(dispersed, &nominal_model.aero, nominal_model.capsule_contact);
        RunOptions run;
        run.seed = caseSeed(o.seed, static_cast<std::uint64_t>(c));
        run.impose = imposed(dispersed, o, values);
        Simulation sim(model, run);
        r = sim.run();
        contact_text = contactRows(point, c, r, model);
      } catch (const std::exception& e) {
        r = CaseResult{};
        r.outcome = Outcome::kNumericFault;
        r.diagnostic = e.what();
      }
      const std::lock_guard<std::mutex> lock(io);
      if (stop) return;  // another worker's write failed: nothing more is written
      contacts.write(contact_text);
      contacts.flush();
      runs.write(runsRow(point, c, values, r) + "\n");
      runs.flush();
      report.steps += r.steps;
      ++report.runs_written;
      if (r.outcome == Outcome::kNumericFault) ++report.failures;
      ++finished;
      if (progress) progress(finished, report.runs);
    }
  };
  runWorkers(o.threads, worker);
  runs.close();
  contacts.close();
  writeGridCsv(o, runs_path, (fs::path(o.out_dir) / "grid.csv").string());
  return report;
}

}  // namespace chutesim::mc
