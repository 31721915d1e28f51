#pragma once
// The capsule's truth state and air data at one instant, computed once per step and shared by the
// forces, the metrics, the recorder and (later) navigation.
#include "core/vec.h"

namespace chutesim {

struct CapsuleSample {
  double t_s = 0;
  Vec3 position_m = Vec3::Zero();     // world ENU; z is altitude
  Vec3 velocity_mps = Vec3::Zero();   // inertial, world
  Quat attitude = Quat::Identity();   // body -> world
  Vec3 wind_mean_mps = Vec3::Zero();      // mean wind at the capsule's altitude (without the gust), world
  Vec3 air_velocity_body = Vec3::Zero();  // velocity relative to the air (wind and gust), body axes
  Vec3 rates_body_radps = Vec3::Zero();   // p, q, r
  double alpha_rad = 0, beta_rad = 0, alpha_total_rad = 0;
  double airspeed_mps = 0, mach = 0, qbar_Pa = 0, density_kgpm3 = 0, speed_of_sound_mps = 0;
  double energy_J = 0;                // eq. 31 from truth
  double altitude() const { return position_m.z(); }
};

}  // namespace chutesim
