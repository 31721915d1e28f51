#pragma once
// The grammar's defaults a scene took (issue 18: no silent defaults): every attribute the scene
// leaves out that has a default, and every optional element it leaves out, so that `chutesim info`
// can list what was not the scene's own. Of the merged scene (after includes and overrides).
#include <string>
#include <vector>

#include "scene/xml_tree.h"

namespace chutesim {

// "sequence/window length = 5" for an attribute left out; "<gravity> (absent: its defaults)" for an
// optional element left out. In document order, elements before their children.
std::vector<std::string> defaultsTaken(const XmlNode& scene);

}  // namespace chutesim
