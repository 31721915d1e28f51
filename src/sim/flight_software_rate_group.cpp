// The flight software's rate group, a stage of Simulation::step (DESIGN.md convention 5: an
// integer rate group of the physics tick). It opens the release window, closes it, navigates, and
// asks each strategy whether to release. An imposed release time (the oracle) replaces the strategy
// and acts at physics-tick resolution.
#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {

// The window's opening rule on a flight-software tick: below its altitude, no earlier than its time
// after mortar fire. The window opens on the first such frame once the flight software runs; a ride
// branches at the first such tick, which is never later.
bool Simulation::windowOpeningDue() const {
  const WindowSpec& window = m_model.scene.sequence.window;
  return m_tick % m_sdr_ticks == 0 && m_result.window_open_time_s < 0 && m_drogue_mortar_time_s >= 0 &&
         m_sample.altitude() < window.open_altitude_m && time() - m_drogue_mortar_time_s >= window.open_min_time_s;
}

void Simulation::runFlightSoftware() {
  const WindowSpec& window = m_model.scene.sequence.window;
  const bool frame = m_sdr_running && m_tick % m_sdr_ticks == 0;
  const bool imposed = m_options.release_offset_s >= 0;
  if (frame) {
    if (windowOpeningDue()) {
      m_result.window_open_time_s = time();
      m_result.window_open_altitude_m = m_sample.altitude();
      m_window_open_tick = m_tick;
      m_window_close_tick = m_tick + ticksFor(window.length_s);
      addEvent("window_open", "");
      if (m_phase == FlightPhase::kDrogueRide || m_phase == FlightPhase::kDrogueDeploy) m_phase = FlightPhase::kWindow;
    }
  }
  if (m_tick == m_window_close_tick) {
    addEvent("window_close", "");
    // The executive's backstop: release is forced at window close whatever the strategy said.
    commandRelease(sdr::ReleaseReason::kForcedAtClose);
  }
  if (m_result.release_command_time_s >= 0) return;
  // Navigation on every frame, imposed release or not, so the recorder (and the predictor
  // benchmark that reads it) sees what the flight software would.
  if (frame) {
    m_last_nav = navigatedState();
    m_nav_known = true;
  }
  if (imposed) {
    if (m_window_open_tick >= 0 && m_tick >= m_window_open_tick + ticksFor(m_options.release_offset_s)) {
      commandRelease(sdr::ReleaseReason::kNone);
    }
    return;
  }
  if (!frame || m_slots.empty()) return;
  const sdr::NavState& nav = m_last_nav;
  for (FlightSoftwareSlot& slot : m_slots) {
    const sdr::Decision d = slot.strategy->step(nav);
    slot.last_decision = d;
    ++slot.frames;
    if (nav.window.open) countConditions(d.telemetry, nav.window.time_since_open_s);
    if ((d.events & sdr::kEventInvalidInput) && slot.invalid_frames++ == 0) {
      const Event e{time(), "sdr_invalid_input", "", m_sample.altitude(), "navigated state out of range; frame ignored"};
      if (m_options.ride) {
        slot.held_event_index = static_cast<long long>(m_result.events.size());
        slot.held_event = e;
      } else {
        m_result.events.push_back(e);
      }
    }
    // A ride stops before its window opens, so only a straight run (one slot) gets here with it open.
    if (d.release && nav.window.open) commandRelease(d.reason);
  }
}

// How often the release conditions held in the open window (case_result.h). Only a straight run
// (one slot) flies with the window open.
void Simulation::countConditions(const sdr::Telemetry& t, double since_open_s) {
  ++m_result.sdr_window_frames;
  if (t.rss_condition) ++m_result.sdr_rss_frames;
  if (t.pitch_condition) ++m_result.sdr_pitch_frames;
  if (t.rss_condition && t.pitch_condition) {
    ++m_result.sdr_both_frames;
    if (m_result.sdr_first_both_s < 0) m_result.sdr_first_both_s = since_open_s;
  }
}

// The truth seen as the flight software sees it, with the window's status.
sdr::NavState Simulation::navigatedState() const {
  const BodyState st = m_world->body(m_capsule);
  NavTruth truth;
  truth.t_s = time();
  truth.position_m = st.position_m;
  truth.velocity_mps = st.velocity_mps;
  truth.attitude = st.orientation;
  truth.rates_body_radps = m_sample.rates_body_radps;
  truth.air_motion_mps = m_sample.wind_mean_mps + m_gust;
  truth.density_kgpm3 = m_sample.density_kgpm3;
  sdr::NavState nav = m_navigation.navigate(truth);
  if (m_window_open_tick >= 0) {
    nav.window.open = true;
    nav.window.time_since_open_s = static_cast<double>(m_tick - m_window_open_tick) * m_h;
    nav.window.time_to_close_s = static_cast<double>(m_window_close_tick - m_tick) * m_h;
  }
  return nav;
}

}  // namespace chutesim
