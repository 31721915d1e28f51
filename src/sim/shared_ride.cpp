// The shared ride (RunOptions::ride): the ride under the drogues flown once for several strategies,
// stopped at the branch point, and branched into straight runs that fly on bit-identically to
// each strategy's own run from the start (tests/sim/shared_ride_test.cpp).
#include <stdexcept>

#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {

void Simulation::runToBranch() {
  if (!m_options.ride) throw std::logic_error("runToBranch() is for a ride");
  while (!m_finished && !m_at_branch) step();
}

void Simulation::requireBranchPoint() const {
  if (!m_options.ride || !(m_at_branch || m_finished)) throw std::logic_error("branch() needs a ride at its branch point");
}

Simulation Simulation::branch(const std::string& strategy) const {
  requireBranchPoint();
  Simulation b(*this);
  b.m_slots.clear();
  for (const FlightSoftwareSlot& slot : m_slots) {
    if (slot.name == strategy) b.m_slots.push_back(slot);
  }
  if (b.m_slots.empty()) throw std::invalid_argument("strategy '" + strategy + "' did not ride");
  b.m_result.strategy = strategy;
  b.adoptFlightSoftware();
  return b;
}

Simulation Simulation::branchScheduled(double release_offset_s, bool end_at_main_inflation) const {
  requireBranchPoint();
  Simulation b(*this);
  b.m_slots.clear();
  b.m_options.release_offset_s = release_offset_s;
  b.m_options.end_at_main_inflation = end_at_main_inflation;
  b.m_result.strategy = "scheduled";
  b.adoptFlightSoftware();
  return b;
}

// A branch becomes a straight run: its strategy's held event goes to its place in the log, and a
// case that ended before its branch point reports its own strategy's counts.
void Simulation::adoptFlightSoftware() {
  m_options.ride = false;
  m_at_branch = false;
  for (FlightSoftwareSlot& slot : m_slots) {
    if (slot.held_event_index >= 0) {
      m_result.events.insert(m_result.events.begin() + slot.held_event_index, slot.held_event);
      slot.held_event_index = -1;
    }
  }
  if (m_finished) countFrames();
}

void Simulation::countFrames() {
  m_result.sdr_frames = m_slots.empty() ? 0 : m_slots.front().frames;
  m_result.sdr_invalid_frames = m_slots.empty() ? 0 : m_slots.front().invalid_frames;
}

}  // namespace chutesim
