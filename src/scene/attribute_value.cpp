#include "scene/attribute_value.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/input_error.h"
#include "core/quoted_input.h"
#include "scene/quantity.h"

namespace chutesim {
namespace {

std::string joinChoices(const AttributeRule& rule) {
  std::string out;
  for (auto c : rule.choices) {
    if (!out.empty()) out += ", ";
    out += c;
  }
  return out;
}

bool inRange(const AttributeRule& rule, double v) {
  if (rule.min_open ? !(v > rule.min) : !(v >= rule.min)) return false;
  if (rule.max_open ? !(v < rule.max) : !(v <= rule.max)) return false;
  return true;
}

std::string formatShort(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void checkAttributeValue(const AttributeRule& rule, XmlAttribute& attribute) {
  const std::string name(rule.name);
  switch (rule.kind) {
    case ValueKind::kQuantity: {
      const Quantity q = parseQuantity(attribute.value, rule.dimension, rule.default_unit, name, attribute.loc);
      // Bounds are written in the default unit; compare there, report in the unit the user wrote.
      const double default_to_si = lookupUnit(rule.default_unit)->toSi;
      const double in_default = q.si / default_to_si;
      if (!inRange(rule, in_default)) {
        const double shown = q.si / q.unit_to_si;
        const std::string unit = q.unit == "1" ? "" : " " + q.unit;
        throw InputError(attribute.loc, "attribute '" + name + "' = " + formatShort(shown) + unit +
                                            " is out of range (must be " +
                                            rule.rangeText(default_to_si / q.unit_to_si, q.unit) + ")");
      }
      attribute.checked_si = q.si;
      return;
    }
    case ValueKind::kInteger: {
      const long long v = parseInteger(attribute.value, name, attribute.loc);
      if (!inRange(rule, static_cast<double>(v))) {
        throw InputError(attribute.loc, "attribute '" + name + "' = " + std::to_string(v) +
                                            " is out of range (must be " + rule.rangeText(1.0, "") + ")");
      }
      attribute.checked_integer = v;
      return;
    }
    case ValueKind::kChoice: {
      for (auto c : rule.choices) {
        if (attribute.value == c) return;
      }
      throw InputError(attribute.loc, "attribute '" + name + "' = " + quotedInput(attribute.value) +
                                          " is not allowed (allowed: " + joinChoices(rule) + ")");
    }
    case ValueKind::kPath:
      if (attribute.value.empty()) throw InputError(attribute.loc, "attribute '" + name + "' is an empty path");
      return;
    case ValueKind::kText:
      return;
  }
}

ElementReader::ElementReader(const XmlNode& node) : m_node(node), m_rule(*findElementRule(node.tag)) {}

const AttributeRule& ElementReader::rule(const std::string& name) const { return *m_rule.attribute(name); }

bool ElementReader::has(const std::string& name) const { return m_node.find(name) != nullptr; }

SourceLoc ElementReader::where(const std::string& name) const {
  const XmlAttribute* a = m_node.find(name);
  return a != nullptr ? a->loc : m_node.loc;
}

std::string ElementReader::valueOrDefault(const std::string& name) const {
  if (const XmlAttribute* a = m_node.find(name)) return a->value;
  const AttributeRule& r = rule(name);
  if (r.default_value.empty() && r.kind != ValueKind::kText) {
    throw InputError(m_node.loc, "missing attribute '" + name + "'");
  }
  return std::string(r.default_value);
}

double ElementReader::number(const std::string& name) const {
  if (const XmlAttribute* a = m_node.find(name)) {
    if (!a->checked_si) throw std::logic_error("attribute '" + name + "' read before the grammar check");
    return *a->checked_si;
  }
  const AttributeRule& r = rule(name);
  return parseQuantity(valueOrDefault(name), r.dimension, r.default_unit, name, m_node.loc).si;
}

long long ElementReader::integer(const std::string& name) const {
  if (const XmlAttribute* a = m_node.find(name)) {
    if (!a->checked_integer) throw std::logic_error("attribute '" + name + "' read before the grammar check");
    return *a->checked_integer;
  }
  return parseInteger(valueOrDefault(name), name, m_node.loc);
}

std::string ElementReader::text(const std::string& name) const { return valueOrDefault(name); }

Vec3 ElementReader::xyz() const { return Vec3(number("x"), number("y"), number("z")); }

const XmlNode* ElementReader::child(const std::string& tag) const {
  for (const auto& c : m_node.children) {
    if (c.tag == tag) return &c;
  }
  return nullptr;
}

std::vector<const XmlNode*> ElementReader::children(const std::string& tag) const {
  std::vector<const XmlNode*> out;
  for (const auto& c : m_node.children) {
    if (c.tag == tag) out.push_back(&c);
  }
  return out;
}

}  // namespace chutesim
