#pragma once
// The names of the release strategies a scene, a command line or a campaign folder may give: the
// paper's three (section III), the no-SDR time trigger, the robust strategy beyond the paper
// (robust_strategy.h) and the oracle. A name read from anywhere is
// checked against these before it is used, above all before it becomes part of a file name.
#include <array>
#include <string_view>

namespace chutesim::sdr {

inline constexpr std::array<std::string_view, 6> kStrategyNames = {"time", "baseline", "modified", "predictor", "robust",
                                                                   "oracle"};

inline bool isStrategyName(std::string_view name) {
  for (const std::string_view known : kStrategyNames) {
    if (name == known) return true;
  }
  return false;
}

}  // namespace chutesim::sdr
