#pragma once
// The linear vehicle of the predictor tests (predictor_test_support.h) as a flight-software team
// gives it to the factory: plain arrays and numbers (chutesim/sdr/strategy_factory.h).
#include <array>

#include "chutesim/sdr/strategy_factory.h"
#include "predictor_test_support.h"

namespace chutesim::sdr::test {

struct LinearVehicleData {
  std::array<double, 2> cm_x{90.0 * kDeg, 240.0 * kDeg};
  std::array<double, 2> cm_y{-0.111 * (90.0 - 165.0) * kDeg, -0.111 * (240.0 - 165.0) * kDeg};
  std::array<double, 2> cn_x{-60.0 * kDeg, 60.0 * kDeg};
  std::array<double, 2> cn_y{-0.107 * (-60.0 - 0.295) * kDeg, -0.107 * (60.0 - 0.295) * kDeg};
  std::array<double, 3> cmq_x{0.0, 90.0 * kDeg, 180.0 * kDeg};
  std::array<double, 3> cmq_y{-0.2, -0.1, -0.3};
  VehicleData vehicle{};

  // The numbers of predictor_test_support.h's linearParams() (the defaults of VehicleModel and
  // EnergyParams), with a damping table.
  LinearVehicleData() {
    const PredictorParams p = linearParams();
    vehicle.reference_area_m2 = p.vehicle.reference_area_m2;
    vehicle.reference_length_m = p.vehicle.reference_length_m;
    vehicle.ixx_kgm2 = p.vehicle.ixx_kgm2;
    vehicle.iyy_kgm2 = p.vehicle.iyy_kgm2;
    vehicle.izz_kgm2 = p.vehicle.izz_kgm2;
    vehicle.drogue_drag_area_m2 = p.vehicle.chute_drag_area_m2;
    for (int i = 0; i < 3; ++i) vehicle.drogue_attach_arm_m[i] = p.vehicle.attach_m[i];
    vehicle.cm_alpha = {cm_x.data(), cm_y.data(), 2};
    vehicle.cn_beta = {cn_x.data(), cn_y.data(), 2};
    vehicle.cmq_alpha_total = {cmq_x.data(), cmq_y.data(), 3};
    vehicle.alpha_trim_rad = p.energy.alpha_trim_rad;
    vehicle.beta_trim_rad = p.energy.beta_trim_rad;
    vehicle.cm_alpha_per_rad = p.energy.cm_alpha_per_rad;
    vehicle.cn_beta_per_rad = p.energy.cn_beta_per_rad;
  }
  LinearVehicleData(const LinearVehicleData&) = delete;
  LinearVehicleData& operator=(const LinearVehicleData&) = delete;
};

}  // namespace chutesim::sdr::test
