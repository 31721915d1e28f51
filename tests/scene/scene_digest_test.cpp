// A scene's content digest (scene/scene_digest.h), which identifies a campaign: the same content from
// another folder has the same digests; any change to what the scene says, to a file it includes or
// to a table it reads changes one; what only the text's layout says (comments, spacing) does not.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>

#include "scene/scenario_reader.h"
#include "scene/scene_digest.h"
#include "scene_test_support.h"

using namespace chutesim;
using test::ScratchDir;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(test::dataPath(path), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A folder holding base_ok.xml and its tables, as a checkout would, and a top scene including it.
struct SceneFolder {
  ScratchDir dir;
  explicit SceneFolder(const std::string& name, const std::string& extra = "") : dir(name) {
    for (const char* f : {"base_ok.xml", "static_alpha.csv", "static_beta.csv", "damping.csv", "box.obj"}) {
      dir.write(f, readText(f));
    }
    dir.write("top.xml", "<scene title=\"digest\">\n<include file=\"base_ok.xml\"/>\n" + extra + "</scene>\n");
  }
  std::vector<std::pair<std::string, std::string>> digests() const {
    return sceneInputDigests(readScenario(dir.file("top.xml")));
  }
};

}  // namespace

TEST_CASE("scene digest: the same content in two folders has the same digests") {
  const SceneFolder a("digest_a"), b("digest_b");
  const auto da = a.digests(), db = b.digests();
  REQUIRE(da.size() >= 4);
  CHECK(da[0].first == "scene");
  CHECK(da[0].second.size() == 64);
  CHECK(da == db);
}

TEST_CASE("scene digest: comments and spacing are layout, not content") {
  const SceneFolder a("digest_plain"), b("digest_layout", "<!-- a comment -->\n\n");
  CHECK(a.digests() == b.digests());
}

TEST_CASE("scene digest: a changed value, a changed include and a changed table each change a digest") {
  const SceneFolder base("digest_base");
  const auto d0 = base.digests();
  const SceneFolder value("digest_value", "<gravity value=\"9.7\"/>\n");
  CHECK(value.digests()[0].second != d0[0].second);  // the scene's own digest
  CHECK(std::equal(d0.begin() + 1, d0.end(), value.digests().begin() + 1));  // the tables are the same

  const SceneFolder include("digest_include");
  std::string text = readText("base_ok.xml");
  const std::string mass = "<mass value=\"9300\"";
  const size_t at = text.find(mass);
  REQUIRE(at != std::string::npos);
  text.replace(at, mass.size(), "<mass value=\"9301\"");  // a value of the included file
  include.dir.write("base_ok.xml", text);
  CHECK(include.digests()[0].second != d0[0].second);
  // What the top file overrides is not what the scene flies: the included title is not content.
  const SceneFolder overridden("digest_overridden");
  std::string retitled = readText("base_ok.xml");
  const std::string title = "title=\"test base\"";
  REQUIRE(retitled.find(title) != std::string::npos);
  retitled.replace(retitled.find(title), title.size(), "title=\"another\"");
  overridden.dir.write("base_ok.xml", retitled);
  CHECK(overridden.digests() == d0);

  const SceneFolder table("digest_table");
  table.dir.write("damping.csv", readText("damping.csv") + "# edited\n");
  const auto dt = table.digests();
  CHECK(dt[0].second == d0[0].second);
  bool damping_differs = false;
  for (size_t i = 1; i < dt.size(); ++i) {
    if (dt[i].first == "damping table") damping_differs = dt[i].second != d0[i].second;
    else CHECK(dt[i].second == d0[i].second);
  }
  CHECK(damping_differs);
}

TEST_CASE("scene digest: the canonical form separates what escaping must keep apart") {
  // Without escapes, title="a\" b=\"c" and title="a" b="c" could share one text.
  XmlNode one{"scene", {}, {writtenAttribute("title", "a\" b=\"c", {})}, {}};
  XmlNode two{"scene", {}, {writtenAttribute("title", "a", {}), writtenAttribute("b", "c", {})}, {}};
  CHECK(resolvedSceneDigest(one) != resolvedSceneDigest(two));
  XmlNode nested{"scene", {}, {}, {XmlNode{"a", {}, {}, {}}, XmlNode{"b", {}, {}, {}}}};
  XmlNode chained{"scene", {}, {}, {XmlNode{"a", {}, {}, {XmlNode{"b", {}, {}, {}}}}}};
  CHECK(resolvedSceneDigest(nested) != resolvedSceneDigest(chained));
}
