#pragma once
// Scenes for the simulation tests: the shipped scenes, optionally made quiet (no wind, no
// turbulence) so that closed-form results apply.
#include <string>

#include "scene/scenario_reader.h"
#include "scene/scenario_spec.h"
#include "sim/model.h"

namespace chutesim::test {

inline std::string sourcePath(const std::string& relative) { return std::string(CHUTESIM_SOURCE_DIR) + "/" + relative; }

inline ScenarioSpec shippedScene(const std::string& name) { return readScenario(sourcePath("scenes/" + name)); }

inline ScenarioSpec quiet(ScenarioSpec s) {
  s.wind.profile.clear();
  s.wind.shear_per_s = 0;
  s.turbulence.intensity = TurbulenceIntensity::kNone;
  s.turbulence.sigma_mps = -1;
  return s;
}

}  // namespace chutesim::test
