#pragma once
// Checks a merged scene tree against the grammar table: known elements in allowed places, known
// attributes with valid values, required attributes and children present. Throws InputError at
// the first problem in document order. Each attribute keeps its parsed value (XmlAttribute).
#include "scene/xml_tree.h"

namespace chutesim {

void checkGrammar(XmlNode& scene);

}  // namespace chutesim
