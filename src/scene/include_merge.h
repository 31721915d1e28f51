#pragma once
// Includes and overrides. A scene file may start with <include file="..."/> elements; each included
// file is the BASE and the including file OVERRIDES it (later includes override earlier ones).
// Merge rule (also in scenes/README.md):
//  - children are keyed by tag, plus the name attribute for named elements (<parachute>);
//  - a child whose key matches merges attribute by attribute (the override wins), recursively;
//  - LIST elements (attach, stage, point, failure) are replaced wholesale by the override's list
//    if the override has any of that tag under that parent;
//  - an element-wide unit="..." applies within its own file, before merging, so an override never
//    changes the unit of a value written elsewhere.
// Every attribute keeps the SourceLoc of the file that wrote it.
#include <string>

#include "scene/xml_tree.h"

namespace chutesim {

constexpr int kMaxIncludeDepth = 16;
// Files read through includes by one scene, repeats counted: a scene of a few kilobytes naming one
// base hundreds of times would otherwise cost seconds of reading and merging (a fuzzing find).
// The shipped scenes read at most 3.
constexpr int kMaxIncludedFiles = 64;

// Reads `path` (or `text` standing for the file `name`) with includes resolved recursively (paths
// relative to the including file) and merged. Throws InputError for syntax errors, missing
// includes, cycles, too deep nesting, more than kMaxIncludedFiles files, misplaced includes, duplicates within one file and
// element-wide units that do not fit.
XmlNode loadMergedScene(const std::string& path);
XmlNode loadMergedSceneText(const std::string& text, const std::string& name);

// Merges `override_node` into `base` by the rule above (exposed for tests).
void mergeInto(XmlNode& base, const XmlNode& override_node);

}  // namespace chutesim
