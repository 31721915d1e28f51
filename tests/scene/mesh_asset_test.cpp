#include <doctest/doctest.h>

#include "scene/mesh_asset.h"
#include "scene_test_support.h"

using namespace chutesim;
using chutesim::test::dataPath;
using chutesim::test::inputErrorOf;

TEST_CASE("mesh: OBJ groups arrive as named zones of triangles") {
  const MeshAsset m = loadMesh(dataPath("box.obj"), SourceLoc{"s.xml", 4, "mesh"});
  REQUIRE(m.zones.size() == 2);
  CHECK(m.zones[0].name == "heat_shield");
  CHECK(m.zones[0].triangles.size() == 2);  // the quad, triangulated
  CHECK(m.zones[1].name == "backshell");
  CHECK(m.zones[1].triangles.size() == 3);
  for (const auto& z : m.zones) {
    CAPTURE(z.name);
    for (const auto& t : z.triangles) {
      for (int i : t) CHECK((i >= 0 && i < static_cast<int>(z.vertices.size())));
    }
  }
  // The apex vertex is where the file put it (no transform, metres).
  bool apex = false;
  for (const auto& v : m.zones[1].vertices) apex = apex || v.isApprox(Vec3(0.5, 0.5, 1.0));
  CHECK(apex);
}

TEST_CASE("mesh: an unreadable or malformed mesh is an InputError at the given place") {
  const SourceLoc where{"s.xml", 4, "mesh"};
  for (const char* f : {"no_such.obj", "not_a_mesh.obj"}) {
    CAPTURE(f);
    const auto e = inputErrorOf([&] { loadMesh(dataPath(f), where); });
    REQUIRE(e.has_value());
    CHECK(e->where().line == 4);
    CHECK(e->message().find("cannot load mesh") != std::string::npos);
  }
}
