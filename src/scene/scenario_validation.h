#pragma once
// Checks across elements of a built scenario: the parachute set is complete and consistent,
// failures name real canopies, altitudes are ordered, and asset files exist. Throws InputError at
// the attribute the problem is about.
#include "scene/scenario_builder.h"

namespace chutesim {

void validateScenario(const BuiltScenario& built);

}  // namespace chutesim
