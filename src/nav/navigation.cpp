#include "nav/navigation.h"

#include "core/air_angles.h"

namespace chutesim {

sdr::NavState Navigation::navigate(const NavTruth& truth) const {
  const Vec3 position = truth.position_m + m_config.position_error_m;
  const Vec3 velocity = truth.velocity_mps + m_config.velocity_error_mps;
  const bool perfect = m_config.air_data_known;
  // Air-relative velocity: the true one, or the inertial one when the wind is unknown.
  const Vec3 air_velocity = perfect ? velocity - truth.air_motion_mps : velocity;
  const AirAngles angles = airAnglesFromBodyVelocity(truth.attitude.conjugate() * air_velocity);
  const double density = perfect ? truth.density_kgpm3 : m_onboard.at(position.z()).density_kgpm3;

  sdr::NavState nav;
  nav.t_s = truth.t_s;
  nav.altitude_m = position.z();
  nav.alpha_rad = angles.alpha_rad;
  nav.beta_rad = angles.beta_rad;
  nav.p_radps = truth.rates_body_radps.x();
  nav.q_radps = truth.rates_body_radps.y();
  nav.r_radps = truth.rates_body_radps.z();
  nav.vinf_mps = angles.speed_mps;
  nav.qbar_Pa = 0.5 * density * angles.speed_mps * angles.speed_mps;
  return nav;
}

}  // namespace chutesim
