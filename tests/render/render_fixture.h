#pragma once
// Shared by the render tests: a hand-made snapshot (capsule at 1000 m, heat shield forward into a
// downward velocity, one drogue 30 m above on a taut riser), one renderer per test executable, and
// tolerant image measurements (llvmpipe output is not bit-stable across CPUs).
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "render/renderer.h"
#include "render/run_label.h"
#include "snapshot/snapshot.h"

namespace chutesim::render::test {

// Body x (heat shield -> apex) up, body z (apex-side marker) toward the south, where the chase
// camera sits in a vertical descent.
inline Quat nominalAttitude() {
  Mat3 r;
  r.col(0) = Vec3::UnitZ();
  r.col(1) = -Vec3::UnitX();
  r.col(2) = -Vec3::UnitY();
  return Quat(r);
}

inline Snapshot testSnapshot() {
  Snapshot s;
  s.t_s = 123.45;
  s.phase = "drogue_ride";
  s.capsule_position_m = Vec3(0, 0, 1000);
  s.capsule_attitude = nominalAttitude();
  s.capsule_cg_body_m = Vec3(1.1, 0, -0.15);
  s.altitude_m = 1000;
  s.airspeed_mps = 60;
  s.alpha_deg = 180;
  s.beta_deg = 0;
  s.alpha_total_deg = 172;
  s.rates_dps = Vec3(1.5, -3.25, 0.5);
  CanopySnapshot drogue;
  drogue.label = "drogue_1";
  drogue.kind = CanopyKind::kDrogue;
  drogue.present = true;
  drogue.position_m = Vec3(0, 0, 1032.2);
  drogue.air_velocity_mps = Vec3(0, 0, -60);
  drogue.inflation = 1;
  drogue.diameter_m = 7;
  drogue.full_diameter_m = 7;
  s.canopies.push_back(drogue);
  RiserSnapshot riser;
  riser.label = "drogue_1";
  riser.active = true;
  riser.end_a_m = Vec3(0, 0, 1002.2);  // the apex of the capsule
  riser.end_b_m = drogue.position_m;
  riser.rest_length_m = 29.5;
  riser.tension_N = 150e3;
  riser.taut = true;
  s.risers.push_back(riser);
  return s;
}

// Heat shield up, apex down (rotated 180 deg about world y), alpha_total 20 deg.
inline Snapshot apexForwardSnapshot() {
  Snapshot s = testSnapshot();
  s.capsule_attitude = Quat(Eigen::AngleAxisd(kPi, Vec3::UnitY())) * nominalAttitude();
  s.alpha_deg = 20;
  s.alpha_total_deg = 20;
  return s;
}

// The shipped capsule's figures for the tests (a run takes them from its own vehicle): the dial's
// band between the hang under the drogues (146 deg) and the trim (165 deg), risers red at 150 kN.
inline RunLabel testLabel() {
  RunLabel l;
  l.strategy = "predictor";
  l.title = "nominal, case 7";
  l.window_open_time_s = 100;
  l.window_close_time_s = 160;
  l.release_time_s = 120;
  l.trim_band_low_deg = 146;
  l.trim_band_high_deg = 165;
  l.tension_full_scale_N = 150e3;
  return l;
}

// The shipped mesh's sphere about its CG holds it at 2.716 m.
inline constexpr double kTestCapsuleRadius_m = 2.716;

inline CameraSpec testCamera(CameraMode mode = CameraMode::kChase) {
  CameraSpec c;
  c.mode = mode;
  c.capsule_radius_m = kTestCapsuleRadius_m;
  return c;
}

inline std::string sourcePath(const std::string& relative) { return std::string(CHUTESIM_SOURCE_DIR) + "/" + relative; }

inline RendererAssets testAssets() {
  RendererAssets a;
  a.capsule_mesh_path = sourcePath("assets/mesh/capsule.obj");
  return a;
}

// One renderer of the given size, kept for the executable's lifetime (creating one costs shader compiles).
inline Renderer& sharedRenderer(int width, int height) {
  static std::optional<Renderer> r640, r320;
  std::optional<Renderer>& r = width == 640 ? r640 : r320;
  if (!r) r.emplace(width, height, testAssets());
  return *r;
}

inline Image renderOne(const Snapshot& s, const RunLabel& label, const ViewOptions& options = {},
                       CameraSpec camera = testCamera(), int width = 640, int height = 360) {
  Renderer& r = sharedRenderer(width, height);
  r.beginFrame();
  r.drawView(s, label, camera, r.fullFrame(), options);
  Image out = r.endFrame();
  if (const char* dir = std::getenv("CHUTESIM_RENDER_TEST_OUT")) {
    static int n = 0;
    writePng(out, std::string(dir) + "/frame_" + std::to_string(n++) + ".png");
  }
  return out;
}

inline int maxChannelDiff(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
  return d;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  long count = 0;
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
    ++count;
  }
  double cx() const { return 0.5 * (x0 + x1); }
  double cy() const { return 0.5 * (y0 + y1); }
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// Three mains on 50 m risers, one still reefed, a drogue cut away drifting off: for looking at.
inline Snapshot mainClusterSnapshot() {
  Snapshot s = testSnapshot();
  s.phase = "main_inflation";
  s.t_s = 171.2;
  s.alpha_total_deg = 158;
  s.airspeed_mps = 25;
  s.canopies.clear();
  s.risers.clear();
  const Vec3 apex = s.capsule_position_m + Vec3(0, 0, 2.2);
  for (int i = 0; i < 3; ++i) {
    const double az = 2.0 * kPi * i / 3.0 + 0.4;
    CanopySnapshot c;
    c.label = "main_" + std::to_string(i + 1);
    c.kind = CanopyKind::kMain;
    c.present = true;
    c.position_m = apex + 50.0 * Vec3(0.22 * std::cos(az), 0.22 * std::sin(az), 0.975).normalized();
    c.air_velocity_mps = Vec3(0, 0, -25);
    c.full_diameter_m = 30;
    c.diameter_m = i == 2 ? 11 : 30;
    c.reefed = i == 2;
    c.inflation = i == 2 ? 0.4 : 1.0;
    s.canopies.push_back(c);
    RiserSnapshot r;
    r.label = c.label;
    r.active = true;
    r.end_a_m = apex;
    r.end_b_m = c.position_m;
    r.rest_length_m = 49.5;
    r.taut = true;
    r.tension_N = i == 2 ? 30e3 : 95e3;
    s.risers.push_back(r);
  }
  CanopySnapshot d;
  d.label = "drogue_1";
  d.present = true;
  d.released = true;
  d.position_m = s.capsule_position_m + Vec3(40, 25, 60);
  d.air_velocity_mps = Vec3(5, 0, -20);
  d.diameter_m = 4;
  d.full_diameter_m = 7;
  s.canopies.push_back(d);
  CanopySnapshot pilot;
  pilot.label = "pilot_1";
  pilot.kind = CanopyKind::kMainPilot;
  pilot.present = true;
  pilot.position_m = s.capsule_position_m + Vec3(0, 8, 30);
  pilot.air_velocity_mps = Vec3(0, 0, -25);
  s.canopies.push_back(pilot);  // diameter 0: still bagged
  return s;
}

}  // namespace chutesim::render::test
