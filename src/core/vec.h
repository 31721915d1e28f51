#pragma once
// Linear-algebra vocabulary shared by every module. SI units throughout.
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "chutesim/math_constants.h"

namespace chutesim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kStandardGravity = 9.80665;  // m/s^2, US Standard Atmosphere 1976

}  // namespace chutesim
