#pragma once
// What the flight software is given each frame: the navigated state at the strategy's own rate and
// where the release window stands. Plain data; SI units; angles in radians.
namespace chutesim::sdr {

struct WindowStatus {
  bool open = false;             // the release window is open (release may be commanded)
  double time_since_open_s = 0;  // 0 before it opens
  double time_to_close_s = 0;    // time left until the window closes (valid when open)
};

struct NavState {
  double t_s = 0;           // flight-software time
  double altitude_m = 0;
  double alpha_rad = 0;     // [0, 2 pi), paper eq. 9 convention (180 deg = heat shield forward)
  double beta_rad = 0;      // [-pi/2, pi/2]
  double p_radps = 0;       // body rates
  double q_radps = 0;
  double r_radps = 0;
  double qbar_Pa = 0;       // navigated dynamic pressure
  double vinf_mps = 0;      // navigated freestream speed
  WindowStatus window;
};

}  // namespace chutesim::sdr
