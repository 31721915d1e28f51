// The renderer's view of a tick (snapshot/snapshot.h): what the truth model holds, in plain
// numbers, filled into one reused buffer and handed to the snapshot sink.
#include <cmath>

#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"
#include "sim/timeseries_columns.h"

namespace chutesim {
namespace {

CanopyKind snapshotKind(ParachuteKind kind) {
  switch (kind) {
    case ParachuteKind::kDrogue: return CanopyKind::kDrogue;
    case ParachuteKind::kMainPilot: return CanopyKind::kMainPilot;
    case ParachuteKind::kMain: return CanopyKind::kMain;
  }
  return CanopyKind::kMain;
}

}  // namespace

void Simulation::recordSnapshot() {
  // The flight numbers the HUD shows are the time series' own columns, read by the same functions.
  static const TimeseriesColumn& altitude = capsuleColumn("alt_m");
  static const TimeseriesColumn& airspeed = capsuleColumn("speed_mps");
  static const TimeseriesColumn& alpha = capsuleColumn("alpha_deg");
  static const TimeseriesColumn& beta = capsuleColumn("beta_deg");
  static const TimeseriesColumn& alpha_total = capsuleColumn("alpha_total_deg");
  static const TimeseriesColumn& roll = capsuleColumn("p_dps");
  static const TimeseriesColumn& pitch = capsuleColumn("q_dps");
  static const TimeseriesColumn& yaw = capsuleColumn("r_dps");
  const sdr::Telemetry telemetry = m_slots.empty() ? sdr::Telemetry{} : m_slots.front().last_decision.telemetry;
  const RowInputs in{m_sample, m_last_nav, m_nav_known, telemetry};
  Snapshot& s = m_snapshot;
  const CapsuleSample& c = m_sample;
  s.t_s = c.t_s;
  s.phase = std::string(phaseName(m_phase));
  s.capsule_position_m = c.position_m;
  s.capsule_attitude = c.attitude;
  s.capsule_cg_body_m = m_model.scene.vehicle.cg();
  s.altitude_m = altitude.value(in);
  s.airspeed_mps = airspeed.value(in);
  s.alpha_deg = alpha.value(in);
  s.beta_deg = beta.value(in);
  s.alpha_total_deg = alpha_total.value(in);
  s.rates_dps = Vec3(roll.value(in), pitch.value(in), yaw.value(in));
  s.canopies.resize(m_canopies.size());
  s.risers.resize(m_canopies.size());
  for (size_t i = 0; i < m_canopies.size(); ++i) {
    const Canopy& canopy = m_canopies[i];
    const ParachuteSpec& spec = *canopy.spec;
    CanopySnapshot& out = s.canopies[i];
    out.label = canopy.label;
    out.kind = snapshotKind(spec.kind);
    out.present = canopy.body >= 0;
    out.released = canopy.phase == CanopyPhase::kReleased;
    out.full_diameter_m = spec.nominal_diameter_m * spec.inflated_diameter_ratio;
    out.inflation = canopy.inflation.started() ? canopy.inflation.inflation() : 0.0;
    out.diameter_m = out.full_diameter_m * std::sqrt(out.inflation);  // D_p = D_p,full sqrt(f) (aero/canopy_aero.h)
    out.reefed = canopy.inflation.started() && canopy.inflation.stage() + 1 < static_cast<int>(spec.stages.size());
    if (out.present) {
      const BodyMotion m = m_world->motion(canopy.body);
      out.position_m = m.position_m;
      out.air_velocity_mps = m.velocity_mps - (m_model.wind.at(m.position_m.z()) + m_gust);
    }
    RiserSnapshot& r = s.risers[i];
    r.label = canopy.label;
    r.active = canopy.riser >= 0 && m_world->riserActive(canopy.riser);
    r.rest_length_m = spec.riser.length_m;
    r.line_m.clear();
    r.segment_tension_N.clear();
    r.touching.clear();
    r.leg_anchors_m.clear();
    for (const BridleLeg& leg : canopy.legs_body) r.leg_anchors_m.push_back(c.position_m + c.attitude * leg.anchor_m);
    if (r.active) {
      const RiserState st = m_world->riser(canopy.riser);
      r.end_a_m = st.end_a_m;
      r.end_b_m = st.end_b_m;
      r.tension_N = st.tension_N;
      r.taut = st.taut;
      if (m_world->isLine(canopy.riser)) {
        RiserLineState line = m_world->riserLine(canopy.riser);
        r.touching.assign(line.points_m.size(), 0);
        for (const NodeContact& touch : line.contacts) r.touching[static_cast<size_t>(touch.node)] = 1;
        r.line_m = std::move(line.points_m);
        r.segment_tension_N = std::move(line.tension_N);
      }
    } else {
      r.tension_N = 0;
      r.taut = false;
    }
  }
  s.contact_zones = m_contacts.loadedZones();
  m_options.snapshots->snapshot(s);
}

}  // namespace chutesim
