#pragma once
// The mathematical constants every module uses, without the linear algebra of core/vec.h, so that
// the flight software (src/sdr) has one pi and no Eigen.
namespace chutesim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace chutesim
