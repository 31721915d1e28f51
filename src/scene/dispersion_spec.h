#pragma once
// Monte Carlo dispersions as the scene writes them (<dispersion>, scenes/README.md), and the
// grammar of the paths they name. The scene module owns what a path means syntactically and which
// dimension it takes (so that units are checked at parse time, DESIGN.md convention 3); src/mc owns
// applying a draw to a ScenarioSpec field (mc/dispersion.h) and a test there checks that both
// sides list the same patterns. Header-only so that scene needs no new translation unit.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/source_loc.h"
#include "core/units.h"

namespace chutesim {

struct DispersionSpec {
  enum class Distribution { kNormal, kTruncatedNormal, kUniform, kChoice };
  // add: nominal + draw; scale: nominal * draw; set: draw.
  enum class Mode { kAdd, kScale, kSet };

  std::string path;  // e.g. "parachute.drogue.stage.3.drag_area"
  Distribution dist = Distribution::kNormal;
  Mode mode = Mode::kAdd;
  // Parameters of the DRAW, in SI (dimensionless for scale mode): mean defaults to 0 for add and 1
  // for scale; set has no default mean.
  double mean = 0.0;
  double sigma = 0.0;  // normal, truncated_normal
  double min = 0.0;    // truncated_normal, uniform: the draw lies in [min, max]
  double max = 0.0;
  std::vector<double> values;  // choice: equally likely values of the draw
  SourceLoc loc;               // the <dispersion> element
};

// One dispersible path pattern: literal dot-separated segments, "<name>" (a parachute name: one or
// more segments) and "<k>" (a 1-based whole number without leading zeros).
struct DispersionPathRule {
  std::string_view pattern;
  Dimension dimension;  // of the field in add and set mode (scale mode is dimensionless)
  std::string_view doc;
};

inline const std::vector<DispersionPathRule>& dispersionPathRules() {
  using D = Dimension;
  static const std::vector<DispersionPathRule> rules = {
      {"vehicle.mass", D::kMass, "Capsule mass."},
      {"vehicle.inertia.xx", D::kInertia, "Roll moment of inertia."},
      {"vehicle.inertia.yy", D::kInertia, "Pitch moment of inertia."},
      {"vehicle.inertia.zz", D::kInertia, "Yaw moment of inertia."},
      {"vehicle.cg.x", D::kLength, "CG, structural x."},
      {"vehicle.cg.y", D::kLength, "CG, structural y."},
      {"vehicle.cg.z", D::kLength, "CG, structural z."},
      {"vehicle.aero.cmq_factor", D::kNone, "Factor on the Cmq table."},
      {"vehicle.aero.ca_factor", D::kNone, "Factor on the static CA (alpha table)."},
      {"vehicle.aero.cn_factor", D::kNone, "Factor on the static CN (alpha table)."},
      {"vehicle.aero.cm_factor", D::kNone, "Factor on the static Cm about the MRP (alpha table)."},
      {"vehicle.aero.cy_factor", D::kNone, "Factor on the static CY (beta table)."},
      {"vehicle.aero.cn_beta_factor", D::kNone, "Factor on the static Cn about the MRP (beta table)."},
      {"parachute.<name>.stage.<k>.drag_area", D::kArea, "CdS of stage k (1-based)."},
      {"parachute.<name>.stage.<k>.fill_time", D::kTime, "Fixed fill time of stage k."},
      {"parachute.<name>.stage.<k>.fill_constant", D::kNone, "Fill constant of stage k."},
      {"parachute.<name>.drag_area_scale", D::kNone, "Factor on every stage's drag area; nominal 1."},
      {"parachute.<name>.riser.length", D::kLength, "Riser length."},
      {"parachute.<name>.riser.stiffness", D::kStiffness, "Riser stiffness."},
      {"parachute.<name>.riser.damping", D::kDamping, "Riser damping."},
      {"parachute.<name>.riser.twist_arm", D::kLength, "Riser twist arm."},
      {"initial.altitude", D::kLength, "Initial altitude."},
      {"initial.speed", D::kVelocity, "Initial air-relative speed."},
      {"initial.flight_path", D::kAngle, "Initial flight-path angle."},
      {"initial.heading", D::kAngle, "Initial heading."},
      {"initial.alpha", D::kAngle, "Initial angle of attack."},
      {"initial.beta", D::kAngle, "Initial sideslip."},
      {"initial.bank", D::kAngle, "Initial bank angle."},
      {"initial.rates.p", D::kAngularRate, "Initial roll rate."},
      {"initial.rates.q", D::kAngularRate, "Initial pitch rate."},
      {"initial.rates.r", D::kAngularRate, "Initial yaw rate."},
      {"wind.speed_scale", D::kNone, "Factor on every wind profile speed."},
      {"wind.direction_offset", D::kAngle, "Added to every wind direction."},
      {"wind.shear", D::kFrequency, "Extra d|V|/dz above the lowest point."},
      {"turbulence.sigma", D::kVelocity, "Turbulence sigma (the nominal must be > 0 or set mode used)."},
      {"atmosphere.temperature_offset", D::kTemperature, "Temperature offset."},
      {"atmosphere.density_scale", D::kNone, "Density factor."},
      {"navigation.position_error_x", D::kLength, "Navigated position error, east."},
      {"navigation.position_error_y", D::kLength, "Navigated position error, north."},
      {"navigation.position_error_z", D::kLength, "Navigated position error, up."},
      {"navigation.velocity_error_x", D::kVelocity, "Navigated velocity error, east."},
      {"navigation.velocity_error_y", D::kVelocity, "Navigated velocity error, north."},
      {"navigation.velocity_error_z", D::kVelocity, "Navigated velocity error, up."},
      {"sequence.release_latency", D::kTime, "Release command to cutters."},
  };
  return rules;
}

// A path matched against its rule: the parachute name and stage number where the pattern has them.
struct DispersionPathMatch {
  const DispersionPathRule* rule = nullptr;
  std::string parachute;  // "<name>", else empty
  std::size_t stage = 0;  // "<k>" (1-based), else 0
};

namespace dispersion_path_detail {

inline std::vector<std::string_view> splitDots(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == '.') {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

// Matches path segments [pi..) against pattern segments [qi..); "<name>" takes one or more segments.
inline bool matchFrom(const std::vector<std::string_view>& path, std::size_t pi,
                      const std::vector<std::string_view>& pattern, std::size_t qi, DispersionPathMatch* m) {
  if (qi == pattern.size()) return pi == path.size();
  if (pi == path.size()) return false;
  const std::string_view q = pattern[qi];
  if (q == "<name>") {
    // Leave at least one path segment for each remaining pattern segment.
    const std::size_t rest = pattern.size() - qi - 1;
    for (std::size_t end = path.size() - rest; end > pi; --end) {
      if (!matchFrom(path, end, pattern, qi + 1, m)) continue;
      std::string name;
      for (std::size_t i = pi; i < end; ++i) name.append(i > pi ? "." : "").append(path[i]);
      m->parachute = name;
      return true;
    }
    return false;
  }
  if (q == "<k>") {
    const std::string_view s = path[pi];
    if (s.empty() || s.size() > 6 || s[0] == '0') return false;
    std::size_t k = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
      k = k * 10 + static_cast<std::size_t>(c - '0');
    }
    if (!matchFrom(path, pi + 1, pattern, qi + 1, m)) return false;
    m->stage = k;
    return true;
  }
  return q == path[pi] && matchFrom(path, pi + 1, pattern, qi + 1, m);
}

}  // namespace dispersion_path_detail

// The rule a path matches (and its name and stage), or nothing when it matches none. Names and
// stage numbers are not checked against a scenario here.
inline std::optional<DispersionPathMatch> matchDispersionPath(std::string_view path) {
  const auto segments = dispersion_path_detail::splitDots(path);
  for (const auto s : segments) {
    if (s.empty()) return std::nullopt;  // "", "a..b", ".a", "a."
  }
  for (const auto& rule : dispersionPathRules()) {
    DispersionPathMatch m;
    if (dispersion_path_detail::matchFrom(segments, 0, dispersion_path_detail::splitDots(rule.pattern), 0, &m)) {
      m.rule = &rule;
      return m;
    }
  }
  return std::nullopt;
}

}  // namespace chutesim
