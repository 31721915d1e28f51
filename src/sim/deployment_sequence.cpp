// The deployment sequence, a stage of Simulation::step (docs/architecture.md): mortars fire, bags
// leave, lines stretch and stages begin, and the drogues are released. Events are logged as they
// happen; a state to impose at an event is imposed just before it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"
#include "sim/world_builder.h"

namespace chutesim {

void Simulation::runSequence() {
  const double t = time();
  for (Canopy& c : m_canopies) {
    switch (c.phase) {
      case CanopyPhase::kStowed:
        // A main's baroswitch arms once the drogues are gone (a main by altitude is never flown
        // with its drogues); a drogue's or a pilot's fires on its own.
        if (c.spec->trigger == DeployTrigger::kAltitude && m_sample.altitude() < c.spec->deployAltitude(static_cast<size_t>(c.index)) &&
            (c.spec->kind != ParachuteKind::kMain || m_result.release_time_s >= 0)) {
          fireMortar(c);
          if (c.spec->kind == ParachuteKind::kDrogue && m_drogue_mortar_time_s < 0) {
            m_drogue_mortar_time_s = t;
            m_phase = FlightPhase::kDrogueDeploy;
          }
        } else if (c.spec->trigger == DeployTrigger::kExtraction && c.pilot >= 0) {
          // A pilot pulls the bag when its bridle goes taut; a drogue pulls it at the release
          // (releaseDrogues), its riser handed from the capsule to the bag.
          const Canopy& pilot = m_canopies[static_cast<size_t>(c.pilot)];
          if (pilot.spec->kind == ParachuteKind::kMainPilot && pilot.riser >= 0 && m_world->riser(pilot.riser).taut) {
            extractBag(c);
          }
        }
        break;
      case CanopyPhase::kDeploying:
        if (m_world->riser(c.riser).length_m >= c.spec->riser.length_m) stretchLines(c, t);
        break;
      default:
        break;
    }
  }
}

// The pack leaves the attach point at the mortar speed relative to the capsule; the capsule takes
// the reaction impulse at the same point (momentum is conserved).
void Simulation::fireMortar(Canopy& c) {
  if (c.spec->kind == ParachuteKind::kDrogue) imposeAt("drogue_mortar");
  const BodyState cap = m_world->body(m_capsule);
  const Vec3 dir = cap.orientation * c.spec->mortarDirection(static_cast<size_t>(c.index)).normalized();
  c.body = addCanopyBody(*m_world, *c.spec, cap.pointPosition(c.attach_body),
                         cap.pointVelocity(c.attach_body) + c.spec->mortar_speed_mps * dir);
  m_world->applyImpulse(m_capsule, -c.spec->canopy_mass_kg * c.spec->mortar_speed_mps * dir, c.attach_body);
  rigRiser(c, m_capsule, c.attach_body);
  c.phase = CanopyPhase::kDeploying;
  addEvent("mortar_fire", c.label);
  // A pilot's own lines are short: it starts inflating as it leaves the mortar.
  if (c.spec->kind == ParachuteKind::kMainPilot) {
    c.inflation.start(time(), m_sample.airspeed_mps);
    c.phase = CanopyPhase::kInflating;
  }
}

// The canopy's riser, from point r_body of body `from` to the canopy, with its failure's break load;
// on the capsule, from its bridle's confluence when it has one.
void Simulation::rigRiser(Canopy& c, int from, const Vec3& r_body) {
  c.riser = addParachuteRiser(*m_world, from, r_body, c.body, *c.spec);
  if (c.break_load_N > 0) m_world->setBreakLoad(c.riser, c.break_load_N);
  if (from == m_capsule && !c.legs_body.empty()) m_world->setBridle(c.riser, c.legs_body);
}

// The taut pilot pulls the main's bag off its attach point; the pilot is re-rigged to the bag and
// the main's riser runs from the capsule to the bag.
void Simulation::extractBag(Canopy& main) {
  imposeAt("bag_extraction");
  Canopy& pilot = m_canopies[static_cast<size_t>(main.pilot)];
  const BodyState cap = m_world->body(m_capsule);
  main.body = addCanopyBody(*m_world, *main.spec, cap.pointPosition(main.attach_body), cap.pointVelocity(main.attach_body));
  m_world->removeRiser(pilot.riser);
  m_contacts.closeRiser(pilot.label);
  rigRiser(pilot, main.body, Vec3::Zero());
  rigRiser(main, m_capsule, main.attach_body);
  main.phase = CanopyPhase::kDeploying;
  addEvent("bag_extraction", main.label);
  if (m_result.bag_extraction_time_s < 0) {
    m_result.bag_extraction_time_s = time();
    m_result.alpha_at_bag_extraction_deg = m_sample.alpha_rad * kRadToDeg;
    m_result.beta_at_bag_extraction_deg = m_sample.beta_rad * kRadToDeg;
  }
}

// Line stretch: the riser reaches its length and the first stage starts filling at the canopy's
// airspeed. The first drogue's starts the flight software; the first main's ends free flight.
void Simulation::stretchLines(Canopy& c, double t) {
  if (c.spec->kind == ParachuteKind::kDrogue) imposeAt("drogue_line_stretch");
  if (c.spec->kind == ParachuteKind::kMain) imposeAt("main_line_stretch");
  const BodyMotion st = m_world->motion(c.body);
  const Vec3 v_rel = st.velocity_mps - (m_model.wind.at(st.position_m.z()) + m_gust);
  c.inflation.start(t, v_rel.norm());
  c.phase = CanopyPhase::kInflating;
  addEvent("line_stretch", c.label);
  if (c.spec->kind == ParachuteKind::kDrogue && m_phase == FlightPhase::kDrogueDeploy) {
    m_phase = FlightPhase::kDrogueRide;
    m_sdr_running = true;  // the flight software watches the ride from the first line stretch
  }
  if (c.spec->kind == ParachuteKind::kMain && m_result.main_inflation_start_s < 0) {
    m_result.main_inflation_start_s = t;
    m_result.main_inflation_reached = true;
    m_result.free_flight_s = t - m_result.release_time_s;
    m_phase = FlightPhase::kMainInflation;
  }
}

// The release command (a strategy's, the backstop's at window close, or an imposed one) reaches
// the cutters after the scene's latency; only the first counts.
void Simulation::commandRelease(sdr::ReleaseReason reason) {
  if (m_result.release_command_time_s >= 0) return;
  m_result.release_command_time_s = time();
  m_result.release_reason = m_options.release_offset_s >= 0 && reason == sdr::ReleaseReason::kNone
                                ? "scheduled"
                                : sdr::reasonName(reason);
  m_release_tick = m_tick + ticksFor(m_model.scene.sequence.release_latency_s);
  addEvent("release_command", "", m_result.strategy + ": " + m_result.release_reason);
}

// The cutters fire: every drogue riser goes, the state at release is recorded (the paper's
// release metrics), free flight begins, and the main pilots are mortar deployed (paper, section I).
// A drogue that extracts a main is not let go: its riser is handed over to the main's bag, which it
// pulls out at once (a main with extracted_by naming a drogue).
void Simulation::releaseDrogues() {
  imposeAt("release");
  std::vector<std::size_t> pulled_by_drogue;
  for (std::size_t i = 0; i < m_canopies.size(); ++i) {
    const Canopy& main = m_canopies[i];
    if (main.phase != CanopyPhase::kStowed || main.pilot < 0) continue;
    const Canopy& drogue = m_canopies[static_cast<size_t>(main.pilot)];
    if (drogue.spec->kind == ParachuteKind::kDrogue && drogue.riser >= 0 && m_world->riserActive(drogue.riser)) {
      pulled_by_drogue.push_back(i);
    }
  }
  const auto extracts = [&](int canopy) {
    return std::any_of(pulled_by_drogue.begin(), pulled_by_drogue.end(),
                       [&](std::size_t main) { return m_canopies[main].pilot == canopy; });
  };
  for (std::size_t i = 0; i < m_canopies.size(); ++i) {
    Canopy& c = m_canopies[i];
    if (c.spec->kind != ParachuteKind::kDrogue || c.riser < 0 || extracts(static_cast<int>(i))) continue;
    m_world->removeRiser(c.riser);
    m_contacts.closeRiser(c.label);
    c.phase = CanopyPhase::kReleased;
  }
  const CapsuleSample& s = m_sample;
  m_result.release_time_s = time();
  m_result.release_altitude_m = s.altitude();
  m_result.release_alpha_deg = s.alpha_rad * kRadToDeg;
  m_result.release_beta_deg = s.beta_rad * kRadToDeg;
  m_result.release_alpha_total_deg = s.alpha_total_rad * kRadToDeg;
  m_result.release_p_dps = s.rates_body_radps.x() * kRadToDeg;
  m_result.release_q_dps = s.rates_body_radps.y() * kRadToDeg;
  m_result.release_r_dps = s.rates_body_radps.z() * kRadToDeg;
  m_result.release_qbar_Pa = s.qbar_Pa;
  m_result.release_speed_mps = s.airspeed_mps;
  m_result.energy_at_release_J = s.energy_J;
  m_result.min_alpha_total_deg = s.alpha_total_rad * kRadToDeg;
  m_result.min_alpha_total_time_s = time();
  addEvent("release", "");
  m_phase = FlightPhase::kFreeFlight;
  if (m_model.scene.sequence.end == RunEnd::kRelease) {
    m_end_tick = m_tick + ticksFor(m_model.scene.sequence.run_after_release_s);
  }
  for (Canopy& c : m_canopies) {
    if (c.phase == CanopyPhase::kStowed && c.spec->trigger == DeployTrigger::kRelease) fireMortar(c);
  }
  for (std::size_t main : pulled_by_drogue) extractBag(m_canopies[main]);
}

}  // namespace chutesim
