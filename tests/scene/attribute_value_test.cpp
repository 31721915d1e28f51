// An attribute is parsed once: the grammar check parses, range-checks and keeps its value, and the
// scenario builder's reader takes that value (scene/attribute_value.h).
#include "scene/attribute_value.h"
#include "strict_test.h"

#include <doctest/doctest.h>

#include <stdexcept>

#include "scene/grammar.h"
#include "scene/grammar_check.h"
#include "chutesim/sdr/strategy_names.h"

using namespace chutesim;

namespace {

XmlNode riserNode(const std::string& stiffness) {
  XmlNode n;
  n.tag = "riser";
  n.loc = SourceLoc{"test.xml", 3, "riser"};
  n.attributes.push_back(writtenAttribute("length", "30 m", SourceLoc{"test.xml", 3, "riser"}));
  n.attributes.push_back(writtenAttribute("stiffness", stiffness, SourceLoc{"test.xml", 3, "riser"}));
  return n;
}

}  // namespace

TEST_CASE("attribute values: the check keeps what it parsed, and the reader reads that") {
  XmlNode n = riserNode("40 kN/m");
  const ElementRule& rule = *findElementRule("riser");
  for (XmlAttribute& a : n.attributes) checkAttributeValue(*rule.attribute(a.name), a);
  REQUIRE(n.attributes[1].checked_si.has_value());
  CHECK(*n.attributes[1].checked_si == 40000.0);
  const ElementReader reader(n);
  CHECK(reader.number("stiffness") == 40000.0);
  // The text is not parsed again: changing it after the check changes nothing the reader returns.
  n.attributes[1].value = "not a number";
  CHECK(reader.number("stiffness") == 40000.0);
  // An attribute left out reads the rule's default (twist_arm: 0, a swivel).
  CHECK(reader.number("twist_arm") == 0.0);
}

TEST_CASE("attribute values: a written value the check has not seen is a programming error, not a silent parse") {
  const XmlNode n = riserNode("40 kN/m");
  const ElementReader reader(n);
  CHECK_THROWS_AS(reader.number("stiffness"), std::logic_error);
}

TEST_CASE("the grammar's release strategies are the flight software's, in the same order") {
  // Two lists by necessity (the scene may not see the flight software, DESIGN.md), checked equal.
  const AttributeRule* strategy = findElementRule("release")->attribute("strategy");
  REQUIRE(strategy != nullptr);
  REQUIRE(strategy->choices.size() == sdr::kStrategyNames.size());
  for (std::size_t i = 0; i < strategy->choices.size(); ++i) {
    CAPTURE(i);
    CHECK(strategy->choices[i] == sdr::kStrategyNames[i]);
  }
}
