// scenarioGrammarMarkdown(): the scene reference generated from the grammar table, so that the
// scene README (scenes/README.md) cannot drift from what the reader accepts.
#include <sstream>

#include "scene/grammar.h"
#include "scene/scenario_reader.h"

namespace chutesim {
namespace {

std::string countText(ChildCount c) {
  switch (c) {
    case ChildCount::kOptional: return "optional, at most one";
    case ChildCount::kRequired: return "required, exactly one";
    case ChildCount::kList: return "LIST, any number";
    case ChildCount::kListRequired: return "LIST, at least one";
    case ChildCount::kNamed: return "any number, unique names";
    case ChildCount::kNamedRequired: return "at least one, unique names";
    case ChildCount::kByPath: return "any number, each path once; merged by path";
  }
  return "";
}

std::string countMark(ChildCount c) {
  switch (c) {
    case ChildCount::kOptional: return "?";
    case ChildCount::kRequired: return "";
    case ChildCount::kList: return "*  (list)";
    case ChildCount::kListRequired: return "+  (list)";
    case ChildCount::kNamed: return "*  (by name)";
    case ChildCount::kNamedRequired: return "+  (by name)";
    case ChildCount::kByPath: return "*  (by path)";
  }
  return "";
}

std::string typeText(const AttributeRule& a) {
  switch (a.kind) {
    case ValueKind::kQuantity: return std::string(dimensionName(a.dimension));
    case ValueKind::kInteger: return "whole number";
    case ValueKind::kText: return "text";
    case ValueKind::kPath: return "file path";
    case ValueKind::kChoice: {
      std::string s = "one of:";
      for (auto c : a.choices) s += " `" + std::string(c) + "`";
      return s;
    }
  }
  return "";
}

std::string rangeCell(const AttributeRule& a) {
  if (!a.hasRange()) return "";
  const bool unitless = a.kind != ValueKind::kQuantity || a.default_unit == "1";
  return a.rangeText(1.0, unitless ? "" : a.default_unit);
}

void tree(std::ostringstream& out, const ElementRule& rule, int depth, const std::string& mark) {
  out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << "<" << rule.tag << ">" << mark << "\n";
  for (const auto& c : rule.children) {
    tree(out, *findElementRule(c.tag), depth + 1, countMark(c.count));
  }
}

void element(std::ostringstream& out, const ElementRule& rule, const std::string& parent, ChildCount count) {
  out << "#### `<" << rule.tag << ">`";
  if (!parent.empty()) out << " in `<" << parent << ">` (" << countText(count) << ")";
  out << "\n\n" << rule.doc << "\n\n";
  if (!rule.attributes.empty()) {
    out << "| attribute | type | unit if none written | default | valid range | required |\n";
    out << "|---|---|---|---|---|---|\n";
    for (const auto& a : rule.attributes) {
      const bool dimensional = a.kind == ValueKind::kQuantity && a.dimension != Dimension::kNone;
      std::string def;
      if (!a.default_value.empty()) def.append("`").append(a.default_value).append("`");
      if (a.kind == ValueKind::kText && a.default_value.empty() && !a.required) def = "(empty)";
      out << "| `" << a.name << "` | " << typeText(a) << " | " << (dimensional ? std::string(a.default_unit) : "")
          << " | " << def << " | " << rangeCell(a) << " | " << (a.required ? "yes" : "") << " |\n";
    }
    if (rule.acceptsUnit()) {
      out << "| `unit` | unit symbol | | | must fit every dimensional attribute written without a unit | |\n";
    }
    out << "\n";
    for (const auto& a : rule.attributes) {
      if (!a.doc.empty()) out << "- `" << a.name << "`: " << a.doc << "\n";
    }
    out << "\n";
  }
  for (const auto& c : rule.children) {
    element(out, *findElementRule(c.tag), std::string(rule.tag), c.count);
  }
}

}  // namespace

std::string scenarioGrammarMarkdown() {
  std::ostringstream out;
  out << "### Element tree\n\n"
      << "`?` optional, `*` any number, `+` at least one; (list) elements are replaced wholesale by an "
         "override, (by name) elements merge by their name attribute, (by path) elements are replaced by "
         "the override's element of the same path.\n\n```\n";
  tree(out, sceneRule(), 0, "");
  out << "```\n\n"
      << "### Values\n\n"
      << "A quantity is a finite number optionally followed by one unit, e.g. `length=\"100 ft\"` or "
         "`step=\"2 ms\"`. A value without a unit is in the attribute's default unit: SI, EXCEPT angles, "
         "which default to `deg`, and angular rates, which default to `deg/s`. An element may carry "
         "`unit=\"...\"`: it applies to every dimensional attribute of that element written without a unit "
         "(it is an error if one of them has another dimension). Dimensionless attributes take `1` or `%`. "
         "NaN, infinity, an empty value or anything after the unit is an error; so is a value outside the "
         "valid range (given below in the default unit; errors quote it in the unit you wrote).\n\n"
      << "### Elements\n\n";
  element(out, sceneRule(), "", ChildCount::kRequired);
  out << "### Units\n\n| dimension | SI unit | unit if none written | units accepted |\n|---|---|---|---|\n";
  const Dimension dims[] = {Dimension::kNone,      Dimension::kLength,       Dimension::kMass,
                            Dimension::kTime,      Dimension::kForce,        Dimension::kPressure,
                            Dimension::kAngle,     Dimension::kArea,         Dimension::kVolume,
                            Dimension::kVelocity,  Dimension::kAcceleration, Dimension::kAngularRate,
                            Dimension::kInertia,   Dimension::kStiffness,    Dimension::kDamping,
                            Dimension::kDensity,   Dimension::kLinearDensity, Dimension::kTemperature, Dimension::kFrequency};
  for (Dimension d : dims) {
    out << "| " << dimensionName(d) << " | " << siUnit(d) << " | " << defaultUnitFor(d) << " | " << knownUnits(d)
        << " |\n";
  }
  return out.str();
}

}  // namespace chutesim
