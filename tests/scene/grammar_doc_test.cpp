#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scene/attribute_value.h"
#include "scene/grammar.h"
#include "scene/scenario_reader.h"
#include "scene_test_support.h"

using namespace chutesim;

namespace {
constexpr const char* kBegin = "<!-- grammar:begin -->\n";
constexpr const char* kEnd = "<!-- grammar:end -->";
}  // namespace

// scenes/README.md carries the generated grammar between markers. To refresh it after changing
// the grammar table, run this test with CHUTESIM_UPDATE_GRAMMAR_DOC=1.
TEST_CASE("grammar doc: scenes/README.md holds the generated grammar reference") {
  const std::string path = test::sourcePath("scenes/README.md");
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string readme = buf.str();
  const auto begin = readme.find(kBegin);
  const auto end = readme.find(kEnd);
  REQUIRE_MESSAGE(begin != std::string::npos, "README has no " << kBegin);
  REQUIRE_MESSAGE(end != std::string::npos, "README has no " << kEnd);
  REQUIRE(begin < end);
  const auto body_start = begin + std::string(kBegin).size();
  const std::string generated = scenarioGrammarMarkdown();
  if (std::getenv("CHUTESIM_UPDATE_GRAMMAR_DOC") != nullptr) {
    readme.replace(body_start, end - body_start, generated);
    std::ofstream(path, std::ios::binary) << readme;
    MESSAGE("rewrote the grammar block of " << path);
    return;
  }
  CHECK_MESSAGE(readme.substr(body_start, end - body_start) == generated,
                "scenes/README.md is out of date: run test_scene with CHUTESIM_UPDATE_GRAMMAR_DOC=1");
}

TEST_CASE("grammar doc: every element and attribute of the table appears in the reference") {
  const std::string doc = scenarioGrammarMarkdown();
  for (const auto& rule : grammarRules()) {
    CAPTURE(rule.tag);
    CHECK(doc.find("#### `<" + std::string(rule.tag) + ">`") != std::string::npos);
    for (const auto& a : rule.attributes) {
      CAPTURE(a.name);
      CHECK(doc.find("| `" + std::string(a.name) + "` |") != std::string::npos);
    }
  }
  CHECK(doc.find("1/s") != std::string::npos);
  CHECK(doc.find("slug*ft^2") != std::string::npos);
}

TEST_CASE("grammar: defaults parse and lie in their own ranges") {
  for (const auto& rule : grammarRules()) {
    for (const auto& a : rule.attributes) {
      CAPTURE(rule.tag);
      CAPTURE(a.name);
      CHECK_FALSE((a.required && !a.default_value.empty()));
      if (a.kind != ValueKind::kQuantity && a.kind != ValueKind::kInteger) continue;
      if (a.default_value.empty()) continue;
      XmlAttribute attr = writtenAttribute(std::string(a.name), std::string(a.default_value), SourceLoc{"grammar", 1, std::string(rule.tag)});
      CHECK_NOTHROW(checkAttributeValue(a, attr));
    }
  }
}
