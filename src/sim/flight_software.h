#pragma once
// The flight software the executive flies: the release strategy the scene names, built from the
// same model the truth flies (so the predictor's vehicle parameters come from the truth tables).
#include <memory>
#include <string>
#include <vector>

#include "chutesim/sdr/strategy_factory.h"
#include "nav/navigation.h"
#include "sim/model.h"

namespace chutesim {

// The flight software's plain parameters (chutesim/sdr/strategy_factory.h) from the model: what a
// flight-software team would fill from its own vehicle data, here from the truth model's tables.
// Simplifications (src/sdr/README.md, REQ-PRED): Cm(alpha) about the CG at beta = 0 and Cn(beta)
// at alpha = 180 deg, sampled every 0.5 deg from the truth tables at the window-opening Mach;
// principal inertias; one effective attach point (the mean of the drogues that fly) and their
// summed full-open drag area; trims and slopes from the same tables; the nominal Cmq(alpha_total)
// (the truth's damping table at its nominal factor, 1: a dispersed factor is what the vehicle
// flies, not what the software knows); a robust free-flight horizon of half the free-flight period
// at the window-opening altitude. The tables of `vehicle` point into the vectors here, so the
// object moves but never copies.
struct FlightSoftwareData {
  std::vector<double> cm_alpha_x_rad, cm_alpha, cn_beta_x_rad, cn_beta, cmq_x_rad, cmq;
  sdr::VehicleData vehicle{};
  sdr::ReleaseSettings settings;

  FlightSoftwareData() = default;
  FlightSoftwareData(FlightSoftwareData&&) = default;
  FlightSoftwareData(const FlightSoftwareData&) = delete;
  FlightSoftwareData& operator=(const FlightSoftwareData&) = delete;
};
FlightSoftwareData flightSoftwareData(const Model& model);

// The predictor's and the robust strategy's parameters from the model (through the factory).
sdr::PredictorParams predictorParams(const Model& model);
sdr::RobustParams robustParams(const Model& model);

// A strategy (time, baseline, modified, predictor, robust) built by the factory from
// flightSoftwareData(model); nullptr for the oracle, which the executive drives by a release time
// instead.
std::unique_ptr<sdr::Strategy> makeStrategy(const Model& model, const std::string& name);

NavigationConfig navigationConfig(const ScenarioSpec& scene);

}  // namespace chutesim
