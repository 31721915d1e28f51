#include "sim/timeseries_columns.h"

#include <array>
#include <limits>
#include <stdexcept>

#include "chutesim/math_constants.h"
#include "physics/physics_world.h"

namespace chutesim {
namespace {

double known(bool k, double v) { return k ? v : std::numeric_limits<double>::quiet_NaN(); }

// Captureless lambdas, so each entry holds a plain function pointer.
constexpr std::array kCapsuleColumns = {
    TimeseriesColumn{"t", "s", [](const RowInputs& in) { return in.sample.t_s; }},
    TimeseriesColumn{"alt", "m", [](const RowInputs& in) { return in.sample.altitude(); }},
    TimeseriesColumn{"x", "m", [](const RowInputs& in) { return in.sample.position_m.x(); }},
    TimeseriesColumn{"y", "m", [](const RowInputs& in) { return in.sample.position_m.y(); }},
    TimeseriesColumn{"vx", "mps", [](const RowInputs& in) { return in.sample.velocity_mps.x(); }},
    TimeseriesColumn{"vy", "mps", [](const RowInputs& in) { return in.sample.velocity_mps.y(); }},
    TimeseriesColumn{"vz", "mps", [](const RowInputs& in) { return in.sample.velocity_mps.z(); }},
    TimeseriesColumn{"speed", "mps", [](const RowInputs& in) { return in.sample.airspeed_mps; }},
    TimeseriesColumn{"mach", "", [](const RowInputs& in) { return in.sample.mach; }},
    TimeseriesColumn{"qbar", "Pa", [](const RowInputs& in) { return in.sample.qbar_Pa; }},
    TimeseriesColumn{"alpha", "deg", [](const RowInputs& in) { return in.sample.alpha_rad * kRadToDeg; }},
    TimeseriesColumn{"beta", "deg", [](const RowInputs& in) { return in.sample.beta_rad * kRadToDeg; }},
    TimeseriesColumn{"alpha_total", "deg", [](const RowInputs& in) { return in.sample.alpha_total_rad * kRadToDeg; }},
    TimeseriesColumn{"p", "dps", [](const RowInputs& in) { return in.sample.rates_body_radps.x() * kRadToDeg; }},
    TimeseriesColumn{"q", "dps", [](const RowInputs& in) { return in.sample.rates_body_radps.y() * kRadToDeg; }},
    TimeseriesColumn{"r", "dps", [](const RowInputs& in) { return in.sample.rates_body_radps.z() * kRadToDeg; }},
    TimeseriesColumn{"quat_w", "", [](const RowInputs& in) { return in.sample.attitude.w(); }},
    TimeseriesColumn{"quat_x", "", [](const RowInputs& in) { return in.sample.attitude.x(); }},
    TimeseriesColumn{"quat_y", "", [](const RowInputs& in) { return in.sample.attitude.y(); }},
    TimeseriesColumn{"quat_z", "", [](const RowInputs& in) { return in.sample.attitude.z(); }},
    TimeseriesColumn{"energy", "J", [](const RowInputs& in) { return in.sample.energy_J; }},  // eq. 31 from truth
    TimeseriesColumn{"nav_alpha", "deg", [](const RowInputs& in) { return known(in.nav_known, in.nav.alpha_rad * kRadToDeg); }},
    TimeseriesColumn{"nav_beta", "deg", [](const RowInputs& in) { return known(in.nav_known, in.nav.beta_rad * kRadToDeg); }},
    TimeseriesColumn{"nav_qbar", "Pa", [](const RowInputs& in) { return known(in.nav_known, in.nav.qbar_Pa); }},
    // The rest of the frame the strategy was given, so that a recorded run can be replayed into
    // the flight software frame by frame (examples/sdr_embed): its time, and the window's status.
    TimeseriesColumn{"nav_t", "s", [](const RowInputs& in) { return known(in.nav_known, in.nav.t_s); }},
    TimeseriesColumn{"nav_alt", "m", [](const RowInputs& in) { return known(in.nav_known, in.nav.altitude_m); }},
    TimeseriesColumn{"nav_p", "dps", [](const RowInputs& in) { return known(in.nav_known, in.nav.p_radps * kRadToDeg); }},
    TimeseriesColumn{"nav_q", "dps", [](const RowInputs& in) { return known(in.nav_known, in.nav.q_radps * kRadToDeg); }},
    TimeseriesColumn{"nav_r", "dps", [](const RowInputs& in) { return known(in.nav_known, in.nav.r_radps * kRadToDeg); }},
    TimeseriesColumn{"nav_speed", "mps", [](const RowInputs& in) { return known(in.nav_known, in.nav.vinf_mps); }},
    TimeseriesColumn{"nav_window_open", "", [](const RowInputs& in) { return known(in.nav_known, in.nav.window.open ? 1.0 : 0.0); }},
    TimeseriesColumn{"nav_window_elapsed", "s", [](const RowInputs& in) { return known(in.nav_known, in.nav.window.time_since_open_s); }},
    TimeseriesColumn{"nav_window_left", "s", [](const RowInputs& in) { return known(in.nav_known, in.nav.window.time_to_close_s); }},
    TimeseriesColumn{"sdr_rss", "pct", [](const RowInputs& in) { return known(in.telemetry.rss_pct_known, in.telemetry.rss_pct); }},
    TimeseriesColumn{"sdr_pitch", "pct", [](const RowInputs& in) { return known(in.telemetry.pitch_pct_known, in.telemetry.pitch_pct); }},
    TimeseriesColumn{"sdr_t_go", "s", [](const RowInputs& in) { return known(in.telemetry.prediction_known || in.telemetry.t_go_known, in.telemetry.t_go_s); }},
    TimeseriesColumn{"sdr_energy_now", "J", [](const RowInputs& in) { return known(in.telemetry.prediction_known, in.telemetry.energy_now_J); }},
    TimeseriesColumn{"sdr_energy_min", "J", [](const RowInputs& in) { return known(in.telemetry.prediction_known, in.telemetry.energy_min_J); }},
    TimeseriesColumn{"sdr_score_now", "deg", [](const RowInputs& in) { return known(in.telemetry.score_known, in.telemetry.score_now_deg); }},
    TimeseriesColumn{"sdr_score_best", "deg", [](const RowInputs& in) { return known(in.telemetry.score_known, in.telemetry.score_best_deg); }},
};

constexpr std::array kCanopyColumns = {
    CanopyColumn{"T", "N",
                 [](const Canopy& c, const PhysicsWorld& w) {
                   return c.riser >= 0 && w.riserActive(c.riser) ? w.riser(c.riser).tension_N : 0.0;
                 }},
    CanopyColumn{"CdS", "m2", [](const Canopy& c, const PhysicsWorld&) { return c.body >= 0 ? c.drag_area_m2 : 0.0; }},
};

std::string header(const char* name, const std::string& middle, const char* unit) {
  std::string h = std::string(name) + middle;
  if (*unit != '\0') h += std::string("_") + unit;
  return h;
}

}  // namespace

std::span<const TimeseriesColumn> capsuleColumns() { return kCapsuleColumns; }
std::span<const CanopyColumn> canopyColumns() { return kCanopyColumns; }

const TimeseriesColumn& capsuleColumn(std::string_view name) {
  for (const TimeseriesColumn& c : kCapsuleColumns) {
    if (header(c.name, "", c.unit) == name) return c;
  }
  throw std::invalid_argument("no time-series column " + std::string(name));
}

std::vector<std::string> timeseriesHeader(const std::vector<Canopy>& canopies) {
  std::vector<std::string> names;
  for (const TimeseriesColumn& c : kCapsuleColumns) names.push_back(header(c.name, "", c.unit));
  for (const CanopyColumn& c : kCanopyColumns) {
    for (const Canopy& canopy : canopies) names.push_back(header(c.name, "_" + canopy.label, c.unit));
  }
  return names;
}

void fillTimeseriesRow(const RowInputs& in, const std::vector<Canopy>& canopies, const PhysicsWorld& world,
                       std::vector<double>& row) {
  row.clear();
  for (const TimeseriesColumn& c : kCapsuleColumns) row.push_back(c.value(in));
  for (const CanopyColumn& c : kCanopyColumns) {
    for (const Canopy& canopy : canopies) row.push_back(c.value(canopy, world));
  }
}

}  // namespace chutesim
