#include "sim/snapshot_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/checked_number.h"
#include "core/input_error.h"
#include "core/number_format.h"

namespace chutesim {
namespace {

constexpr const char* kMagic = "# chutesim snapshots v2";
constexpr int kHeadColumns = 20;     // t_s .. r_dps
constexpr int kCanopyColumns = 13;   // kind .. reefed
constexpr int kRiserColumns = 11;    // active .. taut, line
constexpr int kTailColumns = 1;      // contact_zones
// A scene with bridles (issue 18) has one more column before contact_zones: every leg anchor as
// riser:x:y:z (the riser's index in the file's order), joined by ';'. Without, the file is as before.
constexpr const char* kBridleColumn = "bridle_legs";

bool hasBridles(const Snapshot& s) {
  for (const RiserSnapshot& r : s.risers) {
    if (!r.leg_anchors_m.empty()) return true;
  }
  return false;
}

const char* kindName(CanopyKind k) {
  switch (k) {
    case CanopyKind::kDrogue: return "drogue";
    case CanopyKind::kMainPilot: return "main_pilot";
    case CanopyKind::kMain: return "main";
  }
  return "?";
}

std::string header(const Snapshot& s) {
  std::string h = "t_s,phase,x_m,y_m,z_m,quat_w,quat_x,quat_y,quat_z,cg_x_m,cg_y_m,cg_z_m,alt_m,airspeed_mps,"
                  "alpha_deg,beta_deg,alpha_total_deg,p_dps,q_dps,r_dps";
  for (const CanopySnapshot& c : s.canopies) {
    for (const char* f : {"kind", "present", "released", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "inflation",
                          "diameter_m", "full_diameter_m", "reefed"}) {
      h += "," + c.label + "." + f;
    }
  }
  for (const RiserSnapshot& r : s.risers) {
    for (const char* f : {"active", "ax_m", "ay_m", "az_m", "bx_m", "by_m", "bz_m", "rest_length_m", "tension_N", "taut", "line"}) {
      h += "," + r.label + ".riser." + f;
    }
  }
  if (hasBridles(s)) h += std::string(",") + kBridleColumn;
  return h + ",contact_zones";
}

void add(std::string& line, double v) {
  line += ',';
  appendNumber(line, v);
}

void add(std::string& line, const Vec3& v) {
  add(line, v.x());
  add(line, v.y());
  add(line, v.z());
}

// The fields of `text` between `sep`s; an empty text has none.
std::vector<std::string> splitOn(const std::string& text, char sep) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t at = text.find(sep, start);
    out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return out;
    start = at + 1;
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out = splitOn(line, ',');
  if (line.empty()) out.push_back("");
  return out;
}

}  // namespace

SnapshotFileWriter::SnapshotFileWriter(const std::string& path) : m_out(path) {
}

void SnapshotFileWriter::snapshot(const Snapshot& s) {
  if (m_rows == 0) {
    m_bridles = hasBridles(s);
    m_out << std::string(kMagic) + "\n" + header(s) + "\n";
  }
  m_line.clear();
  appendNumber(m_line, s.t_s);
  m_line += ',';
  m_line += s.phase;
  add(m_line, s.capsule_position_m);
  for (double q : {s.capsule_attitude.w(), s.capsule_attitude.x(), s.capsule_attitude.y(), s.capsule_attitude.z()}) add(m_line, q);
  add(m_line, s.capsule_cg_body_m);
  for (double v : {s.altitude_m, s.airspeed_mps, s.alpha_deg, s.beta_deg, s.alpha_total_deg}) add(m_line, v);
  add(m_line, s.rates_dps);
  for (const CanopySnapshot& c : s.canopies) {
    m_line += ',';
    m_line += kindName(c.kind);
    add(m_line, c.present ? 1 : 0);
    add(m_line, c.released ? 1 : 0);
    add(m_line, c.position_m);
    add(m_line, c.air_velocity_mps);
    for (double v : {c.inflation, c.diameter_m, c.full_diameter_m}) add(m_line, v);
    add(m_line, c.reefed ? 1 : 0);
  }
  for (const RiserSnapshot& r : s.risers) {
    add(m_line, r.active ? 1 : 0);
    add(m_line, r.end_a_m);
    add(m_line, r.end_b_m);
    add(m_line, r.rest_length_m);
    add(m_line, r.tension_N);
    add(m_line, r.taut ? 1 : 0);
    // A riser line's points as x:y:z:touching:T, T the tension of the segment that starts there,
    // joined by ';' (empty for a two-point riser).
    m_line += ',';
    for (size_t j = 0; j < r.line_m.size(); ++j) {
      if (j > 0) m_line += ';';
      const Vec3& p = r.line_m[j];
      const double tension = j < r.segment_tension_N.size() ? r.segment_tension_N[j] : 0.0;
      const double values[] = {p.x(), p.y(), p.z(), r.touching[j] ? 1.0 : 0.0, tension};
      for (size_t v = 0; v < 5; ++v) {
        if (v > 0) m_line += ':';
        appendNumber(m_line, values[v]);
      }
    }
  }
  if (m_bridles) {
    m_line += ',';
    bool first = true;
    for (size_t i = 0; i < s.risers.size(); ++i) {
      for (const Vec3& p : s.risers[i].leg_anchors_m) {
        m_line += first ? "" : ";";
        first = false;
        m_line += std::to_string(i);
        for (double v : {p.x(), p.y(), p.z()}) {
          m_line += ':';
          appendNumber(m_line, v);
        }
      }
    }
  }
  m_line += ',';
  for (size_t z = 0; z < s.contact_zones.size(); ++z) m_line += (z > 0 ? ";" : "") + s.contact_zones[z];
  m_line += '\n';
  m_out << m_line;
  ++m_rows;
}

std::vector<Snapshot> readSnapshots(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, ""}, "cannot read the snapshots file");
  std::string line;
  int line_no = 1;
  if (!std::getline(in, line) || line != kMagic) throw InputError(SourceLoc{path, 1, ""}, "not a chutesim snapshots file");
  if (!std::getline(in, line)) throw InputError(SourceLoc{path, 2, ""}, "no header");
  ++line_no;
  const std::vector<std::string> head = split(line);
  const bool bridles = head.size() >= 2 && head[head.size() - 2] == kBridleColumn;
  const size_t body = head.size() - kHeadColumns - kTailColumns - (bridles ? 1 : 0);
  if (head.size() < kHeadColumns + kTailColumns || body % (kCanopyColumns + kRiserColumns) != 0) {
    throw InputError(SourceLoc{path, line_no, ""}, "unexpected header of " + std::to_string(head.size()) + " columns");
  }
  const size_t n = body / (kCanopyColumns + kRiserColumns);
  std::vector<std::string> labels;
  for (size_t i = 0; i < n; ++i) {
    const std::string& first = head[kHeadColumns + i * kCanopyColumns];
    labels.push_back(first.substr(0, first.rfind(".kind")));
  }
  std::vector<Snapshot> out;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> f = split(line);
    if (f.size() != head.size()) {
      throw InputError(SourceLoc{path, line_no, ""}, std::to_string(f.size()) + " fields, the header has " + std::to_string(head.size()));
    }
    size_t k = 0;
    const auto number = [&](const std::string& t, size_t column) {
      return checkedNumber(t, SourceLoc{path, line_no, head[column]});
    };
    const auto num = [&]() {
      ++k;
      return number(f[k - 1], k - 1);
    };
    const auto vec = [&]() {
      const double x = num(), y = num(), z = num();
      return Vec3(x, y, z);
    };
    Snapshot s;
    s.t_s = num();
    s.phase = f[k++];
    s.capsule_position_m = vec();
    const double qw = num(), qx = num(), qy = num(), qz = num();
    s.capsule_attitude = Quat(qw, qx, qy, qz);
    s.capsule_cg_body_m = vec();
    s.altitude_m = num();
    s.airspeed_mps = num();
    s.alpha_deg = num();
    s.beta_deg = num();
    s.alpha_total_deg = num();
    s.rates_dps = vec();
    s.canopies.resize(n);
    s.risers.resize(n);
    for (size_t i = 0; i < n; ++i) {
      CanopySnapshot& c = s.canopies[i];
      c.label = labels[i];
      const std::string& kind = f[k++];
      if (kind == "drogue") {
        c.kind = CanopyKind::kDrogue;
      } else if (kind == "main_pilot") {
        c.kind = CanopyKind::kMainPilot;
      } else if (kind == "main") {
        c.kind = CanopyKind::kMain;
      } else {
        throw InputError(SourceLoc{path, line_no, ""}, "column " + head[k - 1] + ": unknown canopy kind '" + kind + "'");
      }
      c.present = num() != 0;
      c.released = num() != 0;
      c.position_m = vec();
      c.air_velocity_mps = vec();
      c.inflation = num();
      c.diameter_m = num();
      c.full_diameter_m = num();
      c.reefed = num() != 0;
    }
    for (size_t i = 0; i < n; ++i) {
      RiserSnapshot& r = s.risers[i];
      r.label = labels[i];
      r.active = num() != 0;
      r.end_a_m = vec();
      r.end_b_m = vec();
      r.rest_length_m = num();
      r.tension_N = num();
      r.taut = num() != 0;
      const size_t column = k++;
      for (const std::string& point : splitOn(f[column], ';')) {
        const std::vector<std::string> v = splitOn(point, ':');
        if (v.size() != 5) throw InputError(SourceLoc{path, line_no, ""}, "column " + head[column] + ": a point is x:y:z:touching:T");
        r.line_m.emplace_back(number(v[0], column), number(v[1], column), number(v[2], column));
        r.touching.push_back(number(v[3], column) != 0 ? 1 : 0);
        r.segment_tension_N.push_back(number(v[4], column));
      }
      if (!r.segment_tension_N.empty()) r.segment_tension_N.pop_back();  // the last point starts no segment
    }
    if (bridles) {
      const size_t column = k++;
      for (const std::string& leg : splitOn(f[column], ';')) {
        const std::vector<std::string> v = splitOn(leg, ':');
        if (v.size() != 4) throw InputError(SourceLoc{path, line_no, ""}, "column " + head[column] + ": a leg is riser:x:y:z");
        const double riser = number(v[0], column);
        if (!(riser >= 0 && riser < static_cast<double>(n) && riser == std::floor(riser))) {
          throw InputError(SourceLoc{path, line_no, ""}, "column " + head[column] + ": no riser " + v[0]);
        }
        s.risers[static_cast<size_t>(riser)].leg_anchors_m.emplace_back(number(v[1], column), number(v[2], column),
                                                                         number(v[3], column));
      }
    }
    s.contact_zones = splitOn(f[k++], ';');
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace chutesim
