#pragma once
// Linear-algebra vocabulary shared by every module. SI units throughout.
#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace chutesim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kStandardGravity = 9.80665;  // m/s^2, US Standard Atmosphere 1976

}  // namespace chutesim
