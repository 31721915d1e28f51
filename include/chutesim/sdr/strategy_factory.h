#pragma once
// Every release strategy from plain parameters (issue 16): the vehicle as the flight software
// models it and the release settings, filled by a flight-software team from its own vehicle data,
// with the units in the field names. The structs are those of the C interface (chutesim/sdr.h),
// so a C and a C++ application fill the same fields; ReleaseSettings starts at the defaults.
//
// Building checks every number and table and names the first bad field; it is the one place that
// allocates (at initialisation, never in a frame), and it throws nothing.
#include <memory>
#include <string_view>

#include "chutesim/sdr.h"
#include "chutesim/sdr/predictor_strategy.h"
#include "chutesim/sdr/robust_strategy.h"
#include "chutesim/sdr/strategies.h"
#include "chutesim/sdr/strategy.h"

namespace chutesim::sdr {

using VehicleData = chutesim_sdr_vehicle;

struct ReleaseSettings : chutesim_sdr_settings {
  ReleaseSettings() : chutesim_sdr_settings{} { chutesim_sdr_default_settings(this); }
};

// A build's outcome: status CHUTESIM_SDR_OK and the strategy, or an error status, no strategy and
// the field at fault ("vehicle.cn_beta.x_rad", "settings.rate_hz").
struct BuildStatus {
  int status = CHUTESIM_SDR_OK;
  const char* bad_field = "";
  bool ok() const { return status == CHUTESIM_SDR_OK; }
};

struct BuiltStrategy {
  std::unique_ptr<Strategy> strategy;
  BuildStatus status;
};

// The parameters of each strategy, checked, written into `out` (which means nothing after an
// error). The predictor's and the robust strategy's hold three tables, about 35 kB: fill them in
// place, never on a small task stack.
BuildStatus baselineParams(const chutesim_sdr_settings& settings, BaselineParams& out);
BuildStatus modifiedParams(const chutesim_sdr_settings& settings, ModifiedParams& out);
BuildStatus predictorParams(const VehicleData& vehicle, const chutesim_sdr_settings& settings, PredictorParams& out);
BuildStatus robustParams(const VehicleData& vehicle, const chutesim_sdr_settings& settings, RobustParams& out);

// `name` is time, baseline, modified, predictor or robust (strategy_names.h; the oracle is no
// flight software).
BuiltStrategy makeStrategy(std::string_view name, const VehicleData& vehicle, const chutesim_sdr_settings& settings);

}  // namespace chutesim::sdr
