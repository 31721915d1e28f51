#pragma once
// The phases of a run, in the order they occur, as written to timeseries.csv.
#include <string_view>

namespace chutesim {

enum class FlightPhase {
  kPreDeploy,      // before the drogue mortar fires
  kDrogueDeploy,   // mortar fired, drogue lines paying out
  kDrogueRide,     // under the drogue(s), before the release window
  kWindow,         // release window open, drogues still attached
  kFreeFlight,     // drogues cut, before the first main line stretch
  kMainInflation,  // after the first main line stretch (main first-stage inflation on)
};

constexpr std::string_view phaseName(FlightPhase p) {
  switch (p) {
    case FlightPhase::kPreDeploy: return "pre_deploy";
    case FlightPhase::kDrogueDeploy: return "drogue_deploy";
    case FlightPhase::kDrogueRide: return "drogue_ride";
    case FlightPhase::kWindow: return "window";
    case FlightPhase::kFreeFlight: return "free_flight";
    case FlightPhase::kMainInflation: return "main_inflation";
  }
  return "?";
}

}  // namespace chutesim
