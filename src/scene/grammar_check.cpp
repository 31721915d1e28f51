#include "scene/grammar_check.h"

#include "core/input_error.h"
#include "scene/attribute_value.h"
#include "scene/grammar.h"

namespace chutesim {
namespace {

std::string describe(const AttributeRule& a) {
  if (a.kind == ValueKind::kQuantity) {
    std::string s = std::string(dimensionName(a.dimension));
    if (a.dimension != Dimension::kNone) s += ", " + std::string(a.default_unit);
    if (a.hasRange()) s += ", " + a.rangeText(1.0, a.default_unit == "1" ? "" : a.default_unit);
    return s;
  }
  if (a.kind == ValueKind::kInteger) return a.hasRange() ? "whole number " + a.rangeText(1.0, "") : "whole number";
  if (a.kind == ValueKind::kChoice) {
    std::string s;
    for (auto c : a.choices) s += (s.empty() ? "" : "|") + std::string(c);
    return s;
  }
  return a.kind == ValueKind::kPath ? "file path" : "text";
}

void checkElement(XmlNode& node, const ElementRule& rule) {
  for (auto& a : node.attributes) {
    const AttributeRule* r = rule.attribute(a.name);
    if (r == nullptr) {
      throw InputError(a.loc, "attribute '" + a.name + "' is not allowed (allowed: " + rule.allowedAttributes() + ")");
    }
    checkAttributeValue(*r, a);
  }
  for (const auto& r : rule.attributes) {
    if (r.required && node.find(std::string(r.name)) == nullptr) {
      throw InputError(node.loc, "missing required attribute '" + std::string(r.name) + "' (" + describe(r) + ")");
    }
  }
  for (auto& child : node.children) {
    const ChildRule* c = rule.child(child.tag);
    const ElementRule* child_rule = findElementRule(child.tag);
    if (c == nullptr || child_rule == nullptr) {
      throw InputError(child.loc, "element <" + child.tag + "> is not allowed in <" + node.tag +
                                      "> (allowed: " + rule.allowedChildren() + ")");
    }
    checkElement(child, *child_rule);
  }
  for (const auto& c : rule.children) {
    const bool needed = c.count == ChildCount::kRequired || c.count == ChildCount::kListRequired ||
                        c.count == ChildCount::kNamedRequired;
    if (!needed || c.tag == "include") continue;
    bool found = false;
    for (const auto& child : node.children) found = found || child.tag == c.tag;
    if (!found) {
      const std::string how = c.count == ChildCount::kRequired ? "a" : "at least one";
      throw InputError(node.loc, "<" + node.tag + "> needs " + how + " <" + std::string(c.tag) + "> element");
    }
  }
}

}  // namespace

void checkGrammar(XmlNode& scene) {
  if (scene.tag != "scene") {
    throw InputError(scene.loc, "the root element must be <scene>, not <" + scene.tag + ">");
  }
  checkElement(scene, sceneRule());
}

}  // namespace chutesim
