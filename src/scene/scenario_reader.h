#pragma once
// Reading a scene: XML (with includes merged) -> grammar check -> ScenarioSpec -> cross-checks.
// Every problem is a chutesim::InputError naming file, line and element (DESIGN.md conventions 1-3).
// The grammar, units, frames and merge rule are documented in scenes/README.md.
#include <string>

#include "scene/scenario_spec.h"

namespace chutesim {

// Reads the scene file `path`. Throws InputError.
ScenarioSpec readScenario(const std::string& path);

// The same from memory, as if `xml` were the file `name` (includes and asset paths resolve
// relative to name's directory). Throws InputError.
ScenarioSpec readScenarioText(const std::string& xml, const std::string& name);

// Markdown reference of every element and attribute, generated from the grammar table, plus the
// known units. scenes/README.md carries a copy between grammar markers (checked by a test).
std::string scenarioGrammarMarkdown();

}  // namespace chutesim
