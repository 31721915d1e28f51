#include "core/air_angles.h"

#include <algorithm>
#include <cmath>

namespace chutesim {

double wrapTwoPi(double a) {
  double w = std::fmod(a, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  if (w >= 2.0 * kPi) w = 0.0;
  return w;
}

double wrapPi(double a) {
  double w = wrapTwoPi(a);
  return w > kPi ? w - 2.0 * kPi : w;
}

AirAngles airAnglesFromBodyVelocity(const Vec3& v) {
  AirAngles out;
  out.speed_mps = v.norm();
  if (out.speed_mps <= 0.0) return out;
  out.alpha_rad = wrapTwoPi(std::atan2(v.z(), v.x()));
  out.beta_rad = std::asin(std::clamp(v.y() / out.speed_mps, -1.0, 1.0));
  // eq. 32 written with the velocity directly, which avoids the alpha singularity at beta = 90 deg.
  out.alpha_total_rad = std::acos(std::clamp(v.x() / out.speed_mps, -1.0, 1.0));
  return out;
}

Vec3 freestreamDirection(double alpha_rad, double beta_rad) {
  return {std::cos(beta_rad) * std::cos(alpha_rad), std::sin(beta_rad),
          std::cos(beta_rad) * std::sin(alpha_rad)};
}

double totalAngleOfAttack(double alpha_rad, double beta_rad) {
  return std::acos(std::clamp(std::cos(alpha_rad) * std::cos(beta_rad), -1.0, 1.0));
}

Mat3 freestreamToBody(double phi, double alpha, double beta) {
  // Elementary rotations in the passive sense of eq. 4's matrices.
  const auto rx = [](double a) {
    Mat3 m;
    m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
    return m;
  };
  const auto ry = [](double a) {
    Mat3 m;
    m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
    return m;
  };
  const auto rz = [](double a) {
    Mat3 m;
    m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
  };
  // eq. 2: R = R_phi R_-beta R_alpha. The matrices printed in eq. 4 are the transposes, which map
  // a vector from the previous frame into the next; chained, they give eq. 9 for phi = 0.
  return ry(alpha) * rz(-beta) * rx(phi);
}

}  // namespace chutesim
