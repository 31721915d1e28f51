#pragma once
// What a scene flies, as digests (issue 13): a campaign is identified by content, not by the path of
// its scene. The merged scene (after includes and overrides) is digested in a canonical form that
// leaves out file names and lines; every file the scene reads (aero tables, mesh) is digested by its
// bytes. Two scenes with equal digests fly the same cases, wherever their files are.
#include <string>
#include <utility>
#include <vector>

#include "scene/scenario_spec.h"
#include "scene/xml_tree.h"

namespace chutesim {

// SHA-256 of `node` in canonical form: tags, attributes in document order and children, escaped, no
// source locations.
std::string resolvedSceneDigest(const XmlNode& node);

// (what, SHA-256) for the resolved scene and each file it reads, in a fixed order:
// "scene", "static_alpha table", "static_beta table", "damping table" and, when the scene has one,
// "mesh". Throws InputError when a file can no longer be read.
std::vector<std::pair<std::string, std::string>> sceneInputDigests(const ScenarioSpec& spec);

}  // namespace chutesim
