// The renderer's pure geometry: camera placement, canopy poses and riser curves (no GL).
#include <doctest/doctest.h>

#include "render/camera.h"
#include "render/canopy_pose.h"
#include "render/riser_curve.h"
#include "render/run_label.h"
#include "render_fixture.h"
#include "check_near.h"

namespace chutesim::render::test {

TEST_CASE("camera placement is a pure function of the snapshot") {
  const Snapshot s = testSnapshot();
  for (const CameraModeName& m : kCameraModeNames) {
    CAPTURE(m.name);
    CHECK(cameraModeNamed(m.name) == m.mode);
    CameraSpec spec = testCamera();
    spec.mode = m.mode;
    const CameraPose a = placeCamera(s, spec, 16.0 / 9.0), b = placeCamera(s, spec, 16.0 / 9.0);
    CHECK(a.eye_m == b.eye_m);
    CHECK(a.target_m == b.target_m);
    CHECK(a.fov_y_rad == b.fov_y_rad);
    // Never below the capsule by default, but for the view that looks up its risers.
    if (m.mode != CameraMode::kCanopies) CHECK(a.eye_m.z() > s.capsule_position_m.z() - 1e-9);
  }
  CHECK_FALSE(cameraModeNamed("top"));
  // No capsule radius, no camera (issue 18: the distances follow the vehicle, no capsule's default).
  CHECK_THROWS_AS(placeCamera(s, CameraSpec{}, 16.0 / 9.0), std::invalid_argument);
  // Chase: the capsule projects to the middle of the view, 22 m away; heat-shield-forward descent
  // gives a velocity straight down.
  const Viewport vp{0, 0, 1280, 720};
  const CameraPose chase = placeCamera(s, testCamera(), vp.aspect());
  CHECK_NEAR_VEC(capsuleVelocityDirection(s), -Vec3::UnitZ(), 1e-9);
  CHECK((chase.eye_m - s.capsule_position_m).norm() == doctest::Approx(8.1 * kTestCapsuleRadius_m));  // 22 m for it
  const auto c = projectToPixel(chase, vp, s.capsule_position_m);
  REQUIRE(c);
  CHECK(c->x() == doctest::Approx(640).epsilon(1e-6));
  CHECK(c->y() == doctest::Approx(360).epsilon(1e-6));
  // Behind the eye: nothing.
  CHECK_FALSE(projectToPixel(chase, vp, chase.eye_m + (chase.eye_m - chase.target_m)));
  // Side: from the south, whatever the attitude.
  CameraSpec side = testCamera();
  side.mode = CameraMode::kSide;
  const CameraPose sp = placeCamera(apexForwardSnapshot(), side, vp.aspect());
  CHECK(sp.eye_m.y() < s.capsule_position_m.y() - 50);
  CHECK(std::abs(sp.eye_m.x() - s.capsule_position_m.x()) < 1e-9);
}

TEST_CASE("the wide camera frames the capsule and every attached canopy") {
  Snapshot s = testSnapshot();
  CanopySnapshot far = s.canopies[0];
  far.label = "drogue_2";
  far.position_m = Vec3(30, 10, 1040);
  s.canopies.push_back(far);
  CameraSpec spec = testCamera();
  spec.mode = CameraMode::kWide;
  const Viewport vp{0, 0, 640, 360};
  const CameraPose pose = placeCamera(s, spec, vp.aspect());
  for (const Vec3& p : {s.capsule_position_m, canopyPose(s.canopies[0], s).boundCentre(), far.position_m}) {
    const auto px = projectToPixel(pose, vp, p);
    REQUIRE(px);
    CHECK(px->x() > 0);
    CHECK(px->x() < 640);
    CHECK(px->y() > 0);
    CHECK(px->y() < 360);
  }
}

// The canopies view: the capsule near the bottom of the view, every attached canopy above it and
// inside it (the field of view widened to fit, a main cluster included), the eye below the capsule;
// with no canopy out, the chase view.
TEST_CASE("the canopies camera looks up past the capsule at its canopies") {
  CameraSpec spec = testCamera();
  spec.mode = CameraMode::kCanopies;
  for (const Viewport vp : {Viewport{0, 0, 1280, 720}, Viewport{0, 0, 640, 720}}) {
    for (const Snapshot& s : {testSnapshot(), mainClusterSnapshot()}) {
      CAPTURE(vp.width);
      CAPTURE(s.canopies.size());
      const CameraPose pose = placeCamera(s, spec, vp.aspect());
      CHECK(pose.eye_m.z() < s.capsule_position_m.z());
      const auto capsule = projectToPixel(pose, vp, s.capsule_position_m);
      REQUIRE(capsule);
      CHECK(capsule->y() > 0.55 * vp.height);
      CHECK(capsule->y() < vp.height);
      CHECK(std::abs(capsule->x() - 0.5 * vp.width) < 0.05 * vp.width);
      for (const CanopySnapshot& c : s.canopies) {
        if (c.released) continue;
        const CanopyPose cp = canopyPose(c, s);
        if (!cp.visible) continue;
        const auto px = projectToPixel(pose, vp, cp.boundCentre());
        REQUIRE(px);
        CHECK(px->y() < capsule->y());
        CHECK(px->y() > 0);
        CHECK(px->x() > 0);
        CHECK(px->x() < vp.width);
      }
      CHECK(pose.fov_y_rad >= 45 * kDegToRad - 1e-12);
      CHECK(pose.fov_y_rad <= 110 * kDegToRad + 1e-12);
      // The capsule large in view at the default 7 radii: its sphere an eighth of the height or more
      // (the widest field of view, 110 deg, for the main cluster gives 0.148).
      CHECK(capsuleViewFraction(s, pose, kTestCapsuleRadius_m) > 0.125);
    }
  }
  Snapshot bare = testSnapshot();
  bare.canopies.clear();
  const CameraPose fallback = placeCamera(bare, spec, 16.0 / 9.0), chase = placeCamera(bare, testCamera(), 16.0 / 9.0);
  CHECK(fallback.eye_m == chase.eye_m);
  CHECK(fallback.target_m == chase.target_m);
}

TEST_CASE("canopy pose: apex along the riser, reefed narrower and longer, bagged when packed") {
  const Snapshot s = testSnapshot();
  const CanopyPose open = canopyPose(s.canopies[0], s);
  CHECK(open.visible);
  CHECK_FALSE(open.packed);
  CHECK_NEAR_VEC(open.axis, Vec3::UnitZ(), 1e-9);
  CHECK(open.radius_m == doctest::Approx(3.5));
  CHECK_NEAR_VEC(open.confluence_m, s.risers[0].end_b_m, 1e-9);
  Snapshot reefed = s;
  reefed.canopies[0].diameter_m = 2.5;
  reefed.canopies[0].reefed = true;
  const CanopyPose r = canopyPose(reefed.canopies[0], reefed);
  CHECK(r.radius_m < open.radius_m);
  CHECK(r.height_m > open.height_m);
  Snapshot bag = s;
  bag.canopies[0].diameter_m = 0;
  CHECK(canopyPose(bag.canopies[0], bag).packed);
  // No riser: the apex points downwind (against the air velocity).
  Snapshot loose = s;
  loose.risers.clear();
  loose.canopies[0].air_velocity_mps = Vec3(10, 0, 0);
  CHECK_NEAR_VEC(canopyPose(loose.canopies[0], loose).axis, -Vec3::UnitX(), 1e-9);
  Snapshot gone = s;
  gone.canopies[0].present = false;
  CHECK_FALSE(canopyPose(gone.canopies[0], gone).visible);
}

TEST_CASE("riser curve: straight when taut, a sag of the rest length when slack") {
  RiserSnapshot r = testSnapshot().risers[0];
  CHECK(riserPolyline(r).size() == 2);
  r.taut = false;
  r.end_b_m = r.end_a_m + Vec3(16, 0, 12);  // 20 m chord
  r.rest_length_m = 22;
  const auto p = riserPolyline(r, 64);
  REQUIRE(p.size() == 65);
  double length = 0, lowest = 1e9;
  for (std::size_t i = 1; i < p.size(); ++i) length += (p[i] - p[i - 1]).norm();
  for (const auto& q : p) lowest = std::min(lowest, q.z() - r.end_a_m.z() - 12.0 * (q.x() - r.end_a_m.x()) / 16.0);
  CHECK(length == doctest::Approx(22).epsilon(0.02));
  CHECK(lowest < -2);  // it hangs below the chord
  CHECK_NEAR_VEC(p.front(), r.end_a_m, 1e-12);
  CHECK_NEAR_VEC(p.back(), r.end_b_m, 1e-12);
  // Colours: blue at no load, red at full scale and above.
  CHECK(riserTensionColor(0, 150e3).z() > 0.9);
  // The full scale follows the run's peak: the next 1, 2 or 5 times a power of ten kN.
  CHECK(tensionFullScale(161e3) == 200e3);
  CHECK(tensionFullScale(150e3) == 200e3);
  CHECK(tensionFullScale(100e3) == 100e3);
  CHECK(tensionFullScale(42e3) == 50e3);
  CHECK(tensionFullScale(0.7e6) == 1e6);
  CHECK(tensionFullScale(0) == 1e3);
  CHECK(riserTensionColor(200e3, 150e3).x() > 0.9);
  CHECK(riserTensionColor(200e3, 150e3).y() < 0.1);
}

}  // namespace chutesim::render::test
