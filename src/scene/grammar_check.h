#pragma once
// Checks a merged scene tree against the grammar table: known elements in allowed places, known
// attributes with valid values, required attributes and children present. Throws InputError at
// the first problem in document order.
#include "scene/xml_tree.h"

namespace chutesim {

void checkGrammar(const XmlNode& scene);

}  // namespace chutesim
