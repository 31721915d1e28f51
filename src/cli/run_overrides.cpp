#include "cli/run_overrides.h"

#include <charconv>
#include <cmath>

#include "core/number_format.h"
#include "core/quoted_input.h"

namespace chutesim::cli {
namespace {

double number(const Arguments& args, const std::string& name) {
  const std::string v = *args.value(name);
  double out = 0;
  const auto res = std::from_chars(v.data(), v.data() + v.size(), out);
  if (res.ec != std::errc() || res.ptr != v.data() + v.size() || !std::isfinite(out)) {
    throw UsageError{"option --" + name + " wants a number, got " + quotedInput(v)};
  }
  return out;
}

}  // namespace

std::vector<OptionDecl> runOverrideOptions() {
  return {
      {"strategy", "S", "release strategy: time, baseline, modified, predictor, robust, oracle (default: the scene's)"},
      {"rate", "HZ", "flight-software rate in Hz (default: the scene's, 40)"},
      {"latency", "S", "release latency in s, command to cutters (default: the scene's, 0.07)"},
      {"nav", "perfect|wind-unaware", "navigation (default: the scene's)"},
  };
}

void applyRunOverrides(const Arguments& args, ScenarioSpec& scene) {
  if (const auto s = args.value("strategy")) {
    requireStrategyName(*s, "--strategy");
    scene.release.strategy = *s;
  }
  if (args.has("rate")) {
    const double rate = number(args, "rate");
    const double ticks = 1.0 / rate / scene.integration.step_s;
    if (!(rate >= 1 && rate <= 1000) || std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
      throw UsageError{"--rate " + *args.value("rate") + ": must be 1-1000 Hz with a period of a whole number of " +
                       formatNumber(scene.integration.step_s * 1000) + " ms steps"};
    }
    scene.release.rate_hz = rate;
  }
  if (args.has("latency")) {
    const double latency = number(args, "latency");
    if (!(latency >= 0 && latency <= 1)) throw UsageError{"--latency must be in [0, 1] s"};
    scene.sequence.release_latency_s = latency;
  }
  if (const auto n = args.value("nav")) {
    if (*n == "perfect") {
      scene.navigation.mode = NavMode::kPerfect;
    } else if (*n == "wind-unaware") {
      scene.navigation.mode = NavMode::kWindUnaware;
    } else {
      throw UsageError{"--nav must be perfect or wind-unaware, got '" + *n + "'"};
    }
  }
}

}  // namespace chutesim::cli
