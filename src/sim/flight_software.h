#pragma once
// The flight software the executive flies: the release strategy the scene names, built from the
// same model the truth flies (so the predictor's vehicle parameters come from the truth tables).
#include <memory>
#include <string>

#include "nav/navigation.h"
#include "sdr/predictor_strategy.h"
#include "sdr/robust_strategy.h"
#include "sdr/strategy.h"
#include "sim/model.h"

namespace chutesim {

// The predictor's parameters from the model. Simplifications (src/sdr/README.md, REQ-PRED): Cm(alpha)
// about the CG at beta = 0 and Cn(beta) at alpha = 180 deg, sampled every 0.5 deg from the truth
// tables at the window-opening Mach; principal inertias; one effective attach point (the mean of the
// drogues that fly) and their summed full-open drag area; trims and slopes from the same tables.
sdr::PredictorParams predictorParams(const Model& model);

// A strategy (time, baseline, modified, predictor, robust) with the scene's release parameters; nullptr for
// the oracle, which the executive drives by a release time instead.
// The robust strategy's parameters (sdr/robust_strategy.h): the predictor's vehicle with the
// nominal Cmq(alpha_total) table, the same latency and step, and a free-flight horizon of half the
// free-flight period at the window-opening altitude.
sdr::RobustParams robustParams(const Model& model);

std::unique_ptr<sdr::Strategy> makeStrategy(const Model& model, const std::string& name);

NavigationConfig navigationConfig(const ScenarioSpec& scene);

}  // namespace chutesim
