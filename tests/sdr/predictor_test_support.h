#pragma once
// Shared conditions of the predictor tests: the steady descent under one drogue of vehicle.md and a
// vehicle whose static tables are linear across the motion (paper II.A slopes and trims).
#include <vector>

#include "chutesim/sdr/predictor_strategy.h"
#include "paper_vehicle.h"
#include "strategy_test_support.h"  // kPi

namespace chutesim::sdr::test {

constexpr double kDeg = kPi / 180.0;
constexpr double kQbar = 2200.0;  // Pa, one-drogue descent at 8000 ft
constexpr double kVinf = 68.0;    // m/s

// A tool's sink of predict(): every point of the march (a test may allocate).
struct Collected {
  std::vector<PredictedPoint> points;
};
inline void collect(void* ctx, const PredictedPoint& pt) { static_cast<Collected*>(ctx)->points.push_back(pt); }

inline PredictorParams linearParams() {
  PredictorParams p;
  p.vehicle = paperVehicle();
  p.energy = paperEnergy();
  p.step_s = 0.01;  // the step these tests' figures and bounds are stated for
  p.march_step_s = p.step_s;  // the paper's march, an RK4 step per energy (REQ-PRED-11 tests the others)
  VehicleModel& m = p.vehicle;
  m.cm_alpha.n = 2;
  m.cm_alpha.x[0] = 90.0 * kDeg;
  m.cm_alpha.x[1] = 240.0 * kDeg;
  m.cm_alpha.y[0] = -0.111 * (90.0 - 165.0) * kDeg;
  m.cm_alpha.y[1] = -0.111 * (240.0 - 165.0) * kDeg;
  m.cn_beta.n = 2;
  m.cn_beta.x[0] = -60.0 * kDeg;
  m.cn_beta.x[1] = 60.0 * kDeg;
  m.cn_beta.y[0] = -0.107 * (-60.0 - 0.295) * kDeg;
  m.cn_beta.y[1] = -0.107 * (60.0 - 0.295) * kDeg;
  return p;
}

}  // namespace chutesim::sdr::test
