// Sampling the truth, the first stage of each tick: the capsule's state, the air at its altitude
// (mean wind plus this step's gust), its air angles and eq. 31's energy, computed once and shared
// by the forces, the sequence, the metrics, the recorder and navigation.
#include "core/air_angles.h"
#include "physics/physics_world.h"
#include "sim/simulation.h"

namespace chutesim {

void Simulation::sampleCapsule() {
  const BodyState st = m_world->body(m_capsule);
  CapsuleSample& s = m_sample;
  s.t_s = time();
  s.position_m = st.position_m;
  s.velocity_mps = st.velocity_mps;
  s.attitude = st.orientation;
  s.rates_body_radps = st.omega_body();
  const AirState air = m_model.atmosphere.at(st.position_m.z());
  s.density_kgpm3 = air.density_kgpm3;
  s.speed_of_sound_mps = air.speed_of_sound_mps;
  s.wind_mean_mps = m_model.wind.at(st.position_m.z());
  const Vec3 air_velocity = st.velocity_mps - (s.wind_mean_mps + m_gust);
  s.air_velocity_body = st.orientation.conjugate() * air_velocity;
  const AirAngles angles = airAnglesFromBodyVelocity(s.air_velocity_body);
  s.alpha_rad = angles.alpha_rad;
  s.beta_rad = angles.beta_rad;
  s.alpha_total_rad = angles.alpha_total_rad;
  s.airspeed_mps = angles.speed_mps;
  s.mach = s.airspeed_mps / air.speed_of_sound_mps;
  s.qbar_Pa = 0.5 * air.density_kgpm3 * s.airspeed_mps * s.airspeed_mps;
  s.energy_J = sdr::rotationalEnergy(m_model.energy, s.qbar_Pa, s.alpha_rad, s.beta_rad,
                                     s.rates_body_radps.y(), s.rates_body_radps.z());
}

}  // namespace chutesim
