// Contact recording, a stage of Simulation::step after each physics step: every riser line's
// touches on the capsule, by zone (sim/contact_recorder.h keeps the intervals, peaks and damage).
#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {

void Simulation::recordContacts() {
  if (!m_model.capsule_contact) return;
  for (const Canopy& c : m_canopies) {
    if (c.riser < 0 || !m_world->riserActive(c.riser) || !m_world->isLine(c.riser)) continue;
    m_contacts.update(time(), m_h, c.label, m_world->riserContacts(c.riser), m_capsule,
                      c.spec->riser.line->contact_threshold_N);
  }
}


}  // namespace chutesim
