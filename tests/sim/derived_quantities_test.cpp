// The vehicle figures derived from the scene (sim/derived_quantities.h) for vehicles other than the
// shipped one (issue 18): the drogues' lever arm is their resultant's, each arm weighted by its
// drogue's share of the drag area.
#include <doctest/doctest.h>

#include "scene_fixture.h"
#include "sim/model.h"

using namespace chutesim;

TEST_CASE("the drogues' lever arm is weighted by their drag areas") {
  ScenarioSpec scene = test::quiet(test::shippedScene("nominal.xml"));
  const Vec3 cg = scene.vehicle.cg();
  ParachuteSpec* drogue = nullptr;
  for (ParachuteSpec& p : scene.parachutes) {
    if (p.kind == ParachuteKind::kDrogue) drogue = &p;
  }
  REQUIRE(drogue);
  REQUIRE(drogue->attach_m.size() == 2);
  const Vec3 r1 = drogue->attach_m[0] - cg, r2 = drogue->attach_m[1] - cg;
  // Two equal drogues: the plain mean, to the last bit (weights of 1/2 are exact).
  {
    const Model model = buildModel(scene);
    CHECK(model.derived.attach_arm_m == Vec3((r1 + r2) / 2.0));
    CHECK(model.derived.attach_radius_m == (r1.norm() + r2.norm()) / 2.0);
  }
  // The second drogue its own kind, a third of the first's drag area: the arm moves toward the first.
  ParachuteSpec small = *drogue;
  small.name = "small_drogue";
  small.attach_m = {drogue->attach_m[1]};
  for (StageSpec& s : small.stages) s.drag_area_m2 /= 3.0;
  drogue->attach_m = {drogue->attach_m[0]};
  const double big_area = drogue->stages.back().drag_area_m2, small_area = small.stages.back().drag_area_m2;
  scene.parachutes.push_back(small);
  const Model model = buildModel(scene);
  const Vec3 expected = (big_area * r1 + small_area * r2) / (big_area + small_area);
  CHECK(model.derived.drogues == 2);
  CHECK(model.derived.drogue_drag_area_m2 == doctest::Approx(big_area + small_area).epsilon(1e-15));
  for (int i = 0; i < 3; ++i) CHECK(model.derived.attach_arm_m[i] == doctest::Approx(expected[i]).epsilon(1e-14));
  // Not the plain mean: the drogues sit 0.6 m apart in y, so the arm's y moves by 0.15 m.
  CHECK(std::abs(model.derived.attach_arm_m.y() - (r1.y() + r2.y()) / 2.0) > 0.1);
}
