// Imposing a state at an event (stress sweeps, issue 7; RunOptions::impose): a stage that runs
// inside the deployment sequence, just before the event it names, so that the event proceeds from
// the imposed state (a bag leaves the turned capsule's attach point, the release records the
// imposed angles).
#include <cmath>

#include "core/air_angles.h"
#include "core/number_format.h"
#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {

bool isImposableEvent(const std::string& event) {
  return event == "start" || event == "drogue_mortar" || event == "drogue_line_stretch" || event == "release" || event == "bag_extraction" ||
         event == "main_line_stretch";
}

void Simulation::imposeAt(const std::string& event) {
  if (m_options.impose && !m_imposed && m_options.impose->event == event) imposeState();
}

// The least rotation of the body that turns the freestream to the imposed angles: the body-axes
// direction of the air-relative velocity moves from where it is to freestreamDirection(alpha, beta).
// Position and velocity are kept; a rate left NaN keeps its present value.
void Simulation::imposeState() {
  const ImposeSpec& want = *m_options.impose;
  m_imposed = true;
  const BodyState st = m_world->body(m_capsule);
  const AirAngles now = airAnglesFromBodyVelocity(m_sample.air_velocity_body);
  const double alpha = std::isnan(want.alpha_rad) ? now.alpha_rad : want.alpha_rad;
  const double beta = std::isnan(want.beta_rad) ? now.beta_rad : want.beta_rad;
  Quat q = st.orientation;
  if (now.speed_mps > 0) {
    const Vec3 from = freestreamDirection(alpha, beta), to = m_sample.air_velocity_body / now.speed_mps;
    q = (st.orientation * Quat::FromTwoVectors(from, to)).normalized();
  }
  Vec3 rates = st.omega_body();
  for (int i = 0; i < 3; ++i) {
    if (!std::isnan(want.rates_radps[i])) rates[i] = want.rates_radps[i];
  }
  m_world->setBodyState(m_capsule, q, st.velocity_mps, rates);
  sampleCapsule();
  addEvent("imposed_state", "", "alpha " + formatNumber(m_sample.alpha_rad * kRadToDeg) + " deg, beta " +
                                    formatNumber(m_sample.beta_rad * kRadToDeg) + " deg, p q r " +
                                    formatNumber(rates.x() * kRadToDeg) + " " + formatNumber(rates.y() * kRadToDeg) +
                                    " " + formatNumber(rates.z() * kRadToDeg) + " deg/s");
}

}  // namespace chutesim
