#include "scene/scenario_reader.h"

#include "scene/defaults_taken.h"
#include "scene/grammar_check.h"
#include "scene/include_merge.h"
#include "scene/scenario_builder.h"
#include "scene/scenario_validation.h"
#include "scene/scene_digest.h"

namespace chutesim {
namespace {

ScenarioSpec readMerged(XmlNode scene, const std::string& path) {
  checkGrammar(scene);
  BuiltScenario built = buildScenario(scene, path);
  validateScenario(built);
  built.spec.resolved_sha256 = resolvedSceneDigest(scene);
  built.spec.defaults_taken = defaultsTaken(scene);
  return std::move(built.spec);
}

}  // namespace

ScenarioSpec readScenario(const std::string& path) { return readMerged(loadMergedScene(path), path); }

ScenarioSpec readScenarioText(const std::string& xml, const std::string& name) {
  return readMerged(loadMergedSceneText(xml, name), name);
}

}  // namespace chutesim
