#pragma once
// Typed, range-checked values of attributes by their grammar rule, and a reader over one element
// for the scenario builder. Every failure is an InputError at the attribute's own line.
#include <string>
#include <vector>

#include "core/vec.h"
#include "scene/grammar.h"
#include "scene/xml_tree.h"

namespace chutesim {

// Checks one written attribute against its rule: parse, unit, range, choice, and keeps the parsed
// value in the attribute (checked_si, checked_integer). Throws InputError.
void checkAttributeValue(const AttributeRule& rule, XmlAttribute& attribute);

// Reads an element whose structure has already been checked against the grammar.
class ElementReader {
 public:
  explicit ElementReader(const XmlNode& node);

  bool has(const std::string& name) const;
  // Quantities in SI: the written value as the grammar check parsed it, else the rule's default.
  // Missing with no default is an error; a written value the check has not seen is a logic_error.
  double number(const std::string& name) const;
  long long integer(const std::string& name) const;
  std::string text(const std::string& name) const;  // text, choice and path values
  Vec3 xyz() const;                                 // attributes x, y, z as a vector
  // Where an attribute was written, or the element when it was not.
  SourceLoc where(const std::string& name) const;
  const SourceLoc& loc() const { return m_node.loc; }
  const XmlNode& node() const { return m_node; }

  const XmlNode* child(const std::string& tag) const;  // first child with this tag, or nullptr
  std::vector<const XmlNode*> children(const std::string& tag) const;

 private:
  const XmlNode& m_node;
  const ElementRule& m_rule;
  const AttributeRule& rule(const std::string& name) const;
  std::string valueOrDefault(const std::string& name) const;
};

}  // namespace chutesim
