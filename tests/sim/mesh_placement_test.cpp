// A mesh written another way (issue 18): the shipped capsule exported in millimetres, at half size,
// with its axes turned (file x -> structural y, y -> z, z -> x) and its origin 100 mm aft, placed
// back by <mesh unit="mm" scale="2" axes="y z x" x="100"/>, is the same contact solid.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "physics/contact_shape.h"
#include "scene_fixture.h"

using namespace chutesim;

TEST_CASE("a mesh in millimetres, scaled and turned, placed by <mesh> is the shipped solid") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "chutesim_mesh_placement";
  fs::create_directories(dir);
  {
    std::ifstream in(test::sourcePath("assets/mesh/capsule.obj"));
    std::ofstream out(dir / "capsule_mm.obj");
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("v ", 0) != 0) {
        out << line << "\n";
        continue;
      }
      std::istringstream v(line.substr(2));
      double x = 0, y = 0, z = 0;
      v >> x >> y >> z;
      // p = A (2 * 0.001 * f) + (0.1, 0, 0) with A's columns e_y, e_z, e_x: f = (y, z, x - 0.1) / 0.002.
      char buf[160];
      std::snprintf(buf, sizeof buf, "v %.9f %.9f %.9f", y / 0.002, z / 0.002, (x - 0.1) / 0.002);
      out << buf << "\n";
    }
    REQUIRE(out.good());
  }
  {
    std::ofstream scene(dir / "placed.xml");
    scene << "<?xml version=\"1.0\"?>\n<scene>\n  <include file=\""
          << test::sourcePath("scenes/stress/apex_forward_bag_extraction.xml") << "\"/>\n"
          << "  <vehicle>\n    <mesh file=\"capsule_mm.obj\" unit=\"mm\" scale=\"2\" axes=\"y z x\" x=\"100\"/>\n"
          << "  </vehicle>\n</scene>\n";
    REQUIRE(scene.good());
  }
  const Model shipped = buildModel(test::shippedScene("stress/apex_forward_bag_extraction.xml"));
  const Model placed = buildModel(readScenario((dir / "placed.xml").string()));
  REQUIRE(shipped.capsule_contact);
  REQUIRE(placed.capsule_contact);
  CHECK(placed.capsule_contact->zoneNames() == shipped.capsule_contact->zoneNames());
  // The file's 9 decimals of 0.5 um units move each vertex by about 1e-12 m, but the hull drops a
  // profile point within 1e-5 m of the line through its neighbours, and a point that near the
  // threshold may fall the other way: measured up to 7e-8 m apart. The shipped mesh is itself written
  // to 1e-6 m, the bound held here.
  for (const Vec3& p : {Vec3(1.5, 0, 2.2), Vec3(0.1, 0.5, 0.3), Vec3(3.0, 0.2, 0.1), Vec3(2.0, 0.3, 1.6),
                        Vec3(3.4, 0.3, -1.7), Vec3(-0.5, 0, 0)}) {
    CAPTURE(p);
    const ContactQuery a = shipped.capsule_contact->query(p), b = placed.capsule_contact->query(p);
    CHECK(std::abs(b.distance_m - a.distance_m) < 1e-6);
    CHECK(b.zone == a.zone);
  }
  // The same file read as metres is 500 times too large: refused, saying so.
  {
    std::ofstream scene(dir / "metres.xml");
    scene << "<?xml version=\"1.0\"?>\n<scene>\n  <include file=\""
          << test::sourcePath("scenes/stress/apex_forward_bag_extraction.xml") << "\"/>\n"
          << "  <vehicle>\n    <mesh file=\"capsule_mm.obj\" axes=\"y z x\"/>\n  </vehicle>\n</scene>\n";
  }
  CHECK_THROWS_WITH(readScenario((dir / "metres.xml").string()), doctest::Contains("largest diameter about +x is 2510 m"));
  fs::remove_all(dir);
}
