// What a tick leaves behind, a stage of Simulation::step: the time-series row and the renderer's
// snapshot at their rates, after the tick's sequence and flight-software frame, so that a row's
// navigation and telemetry are those of the frame that holds at its time.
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

}  // namespace chutesim
