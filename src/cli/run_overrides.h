#pragma once
// Command-line overrides of a scene's release and navigation settings, checked as the scene reader
// checks them (a bad value is a usage error naming the option).
#include "cli/arguments.h"
#include "scene/scenario_spec.h"

namespace chutesim::cli {

// --strategy, --rate, --latency and --nav, the options applyRunOverrides reads.
std::vector<OptionDecl> runOverrideOptions();

void applyRunOverrides(const Arguments& args, ScenarioSpec& scene);

}  // namespace chutesim::cli
