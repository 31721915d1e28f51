#pragma once
// The scene grammar as one table: every element, its attributes (kind, dimension, default unit,
// default value, valid range, required) and its children. The same table drives validation
// (grammar_check.cpp, attribute_value.cpp), include merging (which children are lists) and the
// generated reference (grammar_markdown.cpp), so the documentation cannot drift from the reader.
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.h"

namespace chutesim {

// The unit a quantity written without one is read in: SI, except angles (deg) and angular rates
// (deg/s), which people write in degrees, and frequencies, written as 1/s (shear).
std::string_view defaultUnitFor(Dimension d);

enum class ValueKind {
  kQuantity,  // a number, optionally followed by a unit of `dimension`
  kInteger,   // a whole number, no unit
  kText,      // free text (names, titles)
  kChoice,    // one of `choices`
  kPath,      // a file path, relative to the file it is written in
};

struct AttributeRule {
  std::string_view name;
  ValueKind kind = ValueKind::kQuantity;
  Dimension dimension = Dimension::kNone;
  std::string_view default_unit;   // symbol used when a value has no unit (quantities only)
  std::string_view default_value;  // as it would be written in XML; empty = none
  bool required = false;
  // Valid range, in default_unit (integers: plain numbers). Infinite = unbounded on that side.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value must be > min (else >= min)
  bool max_open = false;  // true: value must be < max (else <= max)
  std::vector<std::string_view> choices;  // kChoice only
  std::string_view doc;

  // Fluent helpers for writing the table.
  AttributeRule req() const;
  AttributeRule def(std::string_view value) const;
  AttributeRule gt(double v) const;
  AttributeRule ge(double v) const;
  AttributeRule lt(double v) const;
  AttributeRule le(double v) const;
  bool hasRange() const;
  std::string rangeText(double scale, std::string_view unit) const;  // e.g. "> 0 kg", "in [0, 1] s"
};

enum class ChildCount {
  kOptional,      // at most one
  kRequired,      // exactly one
  kList,          // any number; a LIST: an override's list replaces the base's wholesale
  kListRequired,  // a LIST with at least one entry
  kNamed,         // any number, each with a unique name; merged by name
  kNamedRequired, // same, at least one
  kByPath,        // any number, each path once; an override's element replaces the base's of its path
};

struct ChildRule {
  std::string_view tag;
  ChildCount count = ChildCount::kOptional;
};

struct ElementRule {
  std::string_view tag;
  std::string_view doc;
  std::vector<AttributeRule> attributes;
  std::vector<ChildRule> children;

  const AttributeRule* attribute(std::string_view name) const;
  const ChildRule* child(std::string_view tag) const;
  // True when some attribute is a dimensional quantity, so an element-wide unit="..." may apply.
  bool acceptsUnit() const;
  // "a, b, c" (plus "unit" when accepted), for error messages.
  std::string allowedAttributes() const;
  std::string allowedChildren() const;
};

// The root element rule (<scene>) and lookup of any element's rule by tag (tags are unique across
// the grammar). nullptr when unknown.
const ElementRule& sceneRule();
const ElementRule* findElementRule(std::string_view tag);
// Every element rule, root first, in documentation order.
const std::vector<ElementRule>& grammarRules();

bool isListCount(ChildCount c);
bool isNamedCount(ChildCount c);

}  // namespace chutesim
