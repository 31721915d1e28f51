#pragma once
// Navigation: the truth model's state as the flight software sees it (paper IV.A, IV.C).
//  - perfect: truth, including the air data with the true wind and density;
//  - wind-unaware (the paper's default): air data (alpha, beta, qbar, V) derived from the navigated
//    inertial velocity as if the air were still, with the onboard standard atmosphere's density at
//    the navigated altitude; body rates from truth (their errors are negligible, paper IV.C);
//  - constant position and velocity errors per case added to the truth first (the GPS-loss case).
#include "aero/atmosphere.h"
#include "core/vec.h"
#include "chutesim/sdr/nav_state.h"

namespace chutesim {

// What the navigation knows, as plain values (the scene's <navigation> is read into these by the
// executive, sim/flight_software.cpp; nav does not see the scene).
struct NavigationConfig {
  bool air_data_known = false;             // perfect: the true wind and density; else wind-unaware
  Vec3 position_error_m = Vec3::Zero();    // world ENU, constant over the case
  Vec3 velocity_error_mps = Vec3::Zero();  // world ENU, constant over the case
};

// What navigation is given from the truth model.
struct NavTruth {
  double t_s = 0;
  Vec3 position_m = Vec3::Zero();        // world ENU
  Vec3 velocity_mps = Vec3::Zero();      // inertial, world
  Quat attitude = Quat::Identity();      // body -> world
  Vec3 rates_body_radps = Vec3::Zero();
  Vec3 air_motion_mps = Vec3::Zero();    // velocity of the air (mean wind plus gust), world
  double density_kgpm3 = 0;              // true density
};

class Navigation {
 public:
  explicit Navigation(const NavigationConfig& config) : m_config(config) {}
  // The navigated state; the window status is the caller's to fill.
  sdr::NavState navigate(const NavTruth& truth) const;

 private:
  NavigationConfig m_config;
  Atmosphere m_onboard;  // the standard atmosphere the flight computer carries (undispersed)
};

}  // namespace chutesim
