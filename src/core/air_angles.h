#pragma once
// Aerodynamic angles of the paper's convention (sdr-paper.md, section II.C):
// body x points from the heat shield to the apex, so heat-shield-forward flight is alpha_total = 180 deg.
// The freestream velocity in the body frame is v = V [cos b cos a, sin b, cos b sin a] (eq. 9).
#include "core/vec.h"

namespace chutesim {

struct AirAngles {
  double alpha_rad = 0.0;        // [0, 2 pi): atan2(w, u), eq. 9
  double beta_rad = 0.0;         // [-pi/2, pi/2]: asin(v / V), eq. 9
  double alpha_total_rad = 0.0;  // [0, pi]: cos(alpha_total) = cos(alpha) cos(beta), eq. 32
  double speed_mps = 0.0;        // |v|
};

// Angles of the body's air-relative velocity expressed in body axes. A zero velocity gives zero angles.
AirAngles airAnglesFromBodyVelocity(const Vec3& v_body);

// Inverse of eq. 9: unit freestream direction in body axes for given alpha and beta.
Vec3 freestreamDirection(double alpha_rad, double beta_rad);

// Total angle of attack of eq. 32, in [0, pi].
double totalAngleOfAttack(double alpha_rad, double beta_rad);

// Wraps an angle to [0, 2 pi).
double wrapTwoPi(double angle_rad);
// Wraps an angle to (-pi, pi].
double wrapPi(double angle_rad);

// The Euler sequence of eq. 2 (roll by bank phi, yaw by -beta, pitch by alpha) as the matrix that maps
// a vector in freestream axes (x along the air-relative velocity) into body axes:
// freestreamToBody(phi, a, b) * (1, 0, 0) = freestreamDirection(a, b).
Mat3 freestreamToBody(double phi_rad, double alpha_rad, double beta_rad);

}  // namespace chutesim
