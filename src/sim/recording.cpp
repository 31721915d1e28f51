// What a step leaves behind, a stage of Simulation::step: the time-series row and the renderer's
// snapshot at their rates (after the tick's sequence and flight-software frame, so that a row's
// navigation and telemetry are those of the frame that holds at its time), and the riser lines'
// touches on the capsule after each physics step.
#include <algorithm>

#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"
#include "sim/timeseries_columns.h"

namespace chutesim {

void Simulation::recordTick() {
  if (m_tick % m_model.scene.integration.record_every == 0) record();
  if (m_options.snapshots && m_tick % std::max(m_options.snapshot_every, 1) == 0) recordSnapshot();
}

void Simulation::record() {
  if (!m_options.sink) return;
  const sdr::Telemetry telemetry = m_slots.empty() ? sdr::Telemetry{} : m_slots.front().last_decision.telemetry;
  fillTimeseriesRow(RowInputs{m_sample, m_last_nav, m_nav_known, telemetry}, m_canopies, *m_world, m_row);
  m_options.sink->row(m_row, phaseName(m_phase));
}

void Simulation::recordContacts() {
  if (!m_model.capsule_contact) return;
  for (const Canopy& c : m_canopies) {
    if (c.riser < 0 || !m_world->riserActive(c.riser) || !m_world->isLine(c.riser)) continue;
    m_contacts.update(time(), m_h, c.label, m_world->riserContacts(c.riser), m_capsule,
                      c.spec->riser.line->contact_threshold_N);
  }
}

}  // namespace chutesim
