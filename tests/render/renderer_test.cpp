// The renderer end to end on llvmpipe: what a frame shows, checked with tolerant image measurements.
#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>

#include "render/riser_curve.h"
#include "render_fixture.h"

namespace chutesim::render::test {
namespace {

ViewOptions bodiesOnly(bool capsule, bool canopies, bool risers) {
  return ViewOptions{.hud = false, .parts = {.capsule = capsule, .canopies = canopies, .risers = risers}};
}

// Pixels where `a` differs from `b` by more than `threshold` in some channel.
Box differingPixels(const Image& a, const Image& b, int threshold = 24) {
  Box box;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (maxChannelDiff(a, b, x, y) > threshold) box.add(x, y);
    }
  }
  return box;
}

// Orange: bright red with some green and little blue (shading changes brightness, not hue).
bool isApexMarkerColour(const std::uint8_t* p) {
  return p[0] > 150 && p[1] > 0.25 * p[0] && p[1] < 0.65 * p[0] && p[2] < 0.25 * p[0];
}
bool isStrongRed(const std::uint8_t* p) { return p[0] > 200 && p[1] < 70 && p[2] < 70; }
bool isReddish(const std::uint8_t* p) { return p[0] > 150 && p[0] - p[1] > 80 && p[0] - p[2] > 80; }
bool isGrey(const std::uint8_t* p) {
  return p[0] > 100 && p[0] < 215 && std::abs(p[0] - p[1]) < 22 && std::abs(p[1] - p[2]) < 22;
}

// Strongly red pixels of a view, leaving out its top-right corner (the AoA dial).
long strongRedOutsideDial(const Image& im, const Viewport& vp) {  // and outside the riser legend
  long n = 0;
  for (int y = vp.y; y < vp.y + vp.height; ++y) {
    for (int x = vp.x; x < vp.x + vp.width; ++x) {
      const bool dial = x > vp.x + 0.62 * vp.width && y < vp.y + 0.45 * vp.height;
      // The riser-colour legend (bottom right) shows the full-scale red and the contact red always.
      const bool legend = x > vp.x + 0.62 * vp.width && y > vp.y + 0.70 * vp.height;
      if (!dial && !legend && isStrongRed(im.pixel(x, y))) ++n;
    }
  }
  return n;
}

// Whether a pixel within `radius` of (x, y) passes `test`.
template <class F>
bool near(const Image& im, double x, double y, int radius, F test) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
      if (px >= 0 && py >= 0 && px < im.width && py < im.height && test(im.pixel(px, py))) return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("the chase camera shows the capsule at the centre of the frame, at a plausible size") {
  const Snapshot s = testSnapshot();
  const Image background = renderOne(s, testLabel(), bodiesOnly(false, false, false));
  const Image capsule = renderOne(s, testLabel(), bodiesOnly(true, false, false));
  const Box box = differingPixels(capsule, background);
  REQUIRE(box.count > 0);
  INFO("capsule box x " << box.x0 << ".." << box.x1 << " y " << box.y0 << ".." << box.y1 << " pixels " << box.count);
  CHECK(std::abs(box.cx() - 320) < 0.08 * 640);
  CHECK(std::abs(box.cy() - 180) < 0.10 * 360);
  // 5 m across at 22 m with a 45 deg vertical field: about a quarter of the height tall and wide.
  CHECK(box.height() > 0.15 * 360);
  CHECK(box.height() < 0.55 * 360);
  CHECK(box.width() > 0.10 * 640);
  CHECK(box.width() < 0.40 * 640);
  CHECK(box.count > 0.4 * box.width() * box.height());  // a solid body, not a few stray pixels

  // The background itself: sky above, darker sea below.
  const std::uint8_t* sky = background.pixel(320, 2);
  const std::uint8_t* sea = background.pixel(320, 357);
  CHECK(sky[2] > sky[0]);
  CHECK(sea[0] + sea[1] + sea[2] < sky[0] + sky[1] + sky[2]);
}

TEST_CASE("apex forward: the marker moves to the other end of the capsule and the warning appears") {
  const RunLabel label = testLabel();
  const Snapshot nominal = testSnapshot();
  const Snapshot flipped = apexForwardSnapshot();
  // The side camera (fixed direction: from the south, level) sees the same side of both; the chase
  // camera would move with the velocity, which alpha = 20 deg tilts toward the south.
  CameraSpec side = testCamera();
  side.mode = CameraMode::kSide;
  side.distance_m = 22;
  side.elevation_deg = 0;
  const Image bg = renderOne(nominal, label, bodiesOnly(false, false, false), side);
  const Image a = renderOne(nominal, label, bodiesOnly(true, false, false), side);
  const Image b = renderOne(flipped, label, bodiesOnly(true, false, false), side);

  // Marker pixels relative to the capsule's box: nominal (apex up) above the middle, flipped below.
  const auto markerCentre = [&](const Image& im, Box& marker) {
    const Box body = differingPixels(im, bg);
    for (int y = body.y0; y <= body.y1; ++y) {
      for (int x = body.x0; x <= body.x1; ++x) {
        if (isApexMarkerColour(im.pixel(x, y))) marker.add(x, y);
      }
    }
    double sum = 0;
    int n = 0;
    for (int y = body.y0; y <= body.y1; ++y) {
      for (int x = body.x0; x <= body.x1; ++x) {
        if (isApexMarkerColour(im.pixel(x, y))) {
          sum += y;
          ++n;
        }
      }
    }
    return n > 0 ? (sum / n - body.y0) / body.height() : -1.0;
  };
  Box ma, mb;
  const double ya = markerCentre(a, ma), yb = markerCentre(b, mb);
  INFO("marker pixels " << ma.count << " / " << mb.count << ", relative heights " << ya << " / " << yb);
  CHECK(ma.count > 30);
  CHECK(mb.count > 30);
  // The stripe runs 0.9..2.1 m from the nose of a 3.3 m capsule: nearer the heat shield, so low on
  // the upright capsule and high on the flipped one.
  CHECK(ya > 0.5);
  CHECK(yb > 0);
  CHECK(yb < 0.5);
  CHECK(ya - yb > 0.08);

  // Strongly red text only when apex forward (outside the dial, whose needle also turns red). The
  // riser is loaded moderately here: at full scale it would be as red as the warning.
  Snapshot nominal_hud = nominal, flipped_hud = flipped;
  nominal_hud.risers[0].tension_N = flipped_hud.risers[0].tension_N = 60e3;
  const Image hud_nominal = renderOne(nominal_hud, label);
  const Image hud_flipped = renderOne(flipped_hud, label);
  const long red_nominal = strongRedOutsideDial(hud_nominal, Viewport{0, 0, 640, 360});
  const long red_flipped = strongRedOutsideDial(hud_flipped, Viewport{0, 0, 640, 360});
  INFO("strongly red pixels outside the dial: nominal " << red_nominal << ", apex forward " << red_flipped);
  CHECK(red_flipped > 400);
  CHECK(red_nominal < 20);
}

TEST_CASE("the HUD draws text on its panel and shows the snapshot's time") {
  const RunLabel label = testLabel();
  Snapshot s = testSnapshot();
  const Image plain = renderOne(s, label, bodiesOnly(true, true, true));
  const Image with_hud = renderOne(s, label);
  s.t_s = 47.5;
  const Image later = renderOne(s, label);

  // The state panel: top-left, 15 text sizes wide (text size 11 px at 640x360).
  const int x1 = 170, y1 = 130;
  const auto bright = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; };
  long bright_hud = 0, bright_plain = 0, changed = 0;
  double lum_hud = 0, lum_plain = 0;
  for (int y = 0; y < y1; ++y) {
    for (int x = 0; x < x1; ++x) {
      bright_hud += bright(with_hud.pixel(x, y));
      bright_plain += bright(plain.pixel(x, y));
      changed += bright(with_hud.pixel(x, y)) != bright(later.pixel(x, y));
      lum_hud += with_hud.pixel(x, y)[0] + with_hud.pixel(x, y)[1] + with_hud.pixel(x, y)[2];
      lum_plain += plain.pixel(x, y)[0] + plain.pixel(x, y)[1] + plain.pixel(x, y)[2];
    }
  }
  INFO("bright pixels with HUD " << bright_hud << ", without " << bright_plain << ", changed by the time " << changed);
  CHECK(bright_hud > 150);
  CHECK(bright_plain < 10);
  CHECK(lum_hud < lum_plain);  // the panel darkens what is behind it
  CHECK(changed > 15);
}

TEST_CASE("risers: taut and loaded is drawn red along its line, slack is a grey sagging curve") {
  const RunLabel label = testLabel();
  const Snapshot taut = testSnapshot();
  const Viewport vp{0, 0, 640, 360};
  const Image im = renderOne(taut, label, bodiesOnly(false, false, true));
  const CameraPose cam = Renderer::cameraFor(taut, testCamera(), vp);
  int inside = 0, red = 0;
  for (int i = 1; i < 40; ++i) {
    const Vec3 p = taut.risers[0].end_a_m + (taut.risers[0].end_b_m - taut.risers[0].end_a_m) * (i / 40.0);
    const auto px = projectToPixel(cam, vp, p);
    if (!px || px->x() < 3 || px->y() < 3 || px->x() > 636 || px->y() > 356) continue;
    ++inside;
    red += near(im, px->x(), px->y(), 2, isReddish);
  }
  INFO("taut riser: " << red << " of " << inside << " samples reddish");
  REQUIRE(inside > 5);
  CHECK(red >= 0.8 * inside);

  Snapshot slack = testSnapshot();
  slack.risers[0].end_b_m = Vec3(0, 0, 1016.2);  // 14 m chord for a 29.5 m riser
  slack.risers[0].taut = false;
  slack.risers[0].tension_N = 0;
  slack.canopies[0].position_m = slack.risers[0].end_b_m;
  const Image sl = renderOne(slack, label, bodiesOnly(false, false, true));
  const CameraPose cam2 = Renderer::cameraFor(slack, testCamera(), vp);
  const std::vector<Vec3> curve = riserPolyline(slack.risers[0]);
  int inside2 = 0, grey = 0, reddish = 0;
  double max_offset_px = 0;
  const auto a_px = projectToPixel(cam2, vp, slack.risers[0].end_a_m);
  for (std::size_t i = 1; i + 1 < curve.size(); ++i) {
    const auto px = projectToPixel(cam2, vp, curve[i]);
    if (!px || px->x() < 3 || px->y() < 3 || px->x() > 636 || px->y() > 356) continue;
    ++inside2;
    grey += near(sl, px->x(), px->y(), 2, isGrey);
    reddish += near(sl, px->x(), px->y(), 2, isReddish);
    max_offset_px = std::max(max_offset_px, std::abs(px->x() - a_px->x()));
  }
  INFO("slack riser: " << grey << " of " << inside2 << " samples grey, " << reddish << " reddish, sag " << max_offset_px
                       << " px");
  REQUIRE(inside2 > 5);
  CHECK(grey >= 0.8 * inside2);
  CHECK(reddish == 0);
  CHECK(max_offset_px > 20);  // visibly curved, not the straight chord
}

TEST_CASE("two views side by side fill their own halves") {
  Renderer& r = sharedRenderer(640, 360);
  Snapshot left = testSnapshot(), right = apexForwardSnapshot();
  left.risers[0].tension_N = right.risers[0].tension_N = 60e3;
  r.beginFrame();
  r.drawView(left, testLabel(), testCamera(), r.half(0));
  CameraSpec wide = testCamera();
  wide.mode = CameraMode::kWide;
  r.drawView(right, testLabel(), wide, r.half(1));
  const Image& im = r.endFrame();
  if (const char* dir = std::getenv("CHUTESIM_RENDER_TEST_OUT")) writePng(im, std::string(dir) + "/side_by_side.png");
  long black = 0;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) black += im.rgba[i] + im.rgba[i + 1] + im.rgba[i + 2] == 0;
  CHECK(black == 0);  // nothing of the cleared frame is left
  // The apex-forward warning is in the right half only.
  const long red_left = strongRedOutsideDial(im, r.half(0)), red_right = strongRedOutsideDial(im, r.half(1));
  INFO("strongly red pixels: left " << red_left << ", right " << red_right);
  CHECK(red_right > 200);
  CHECK(red_left < 20);
}

TEST_CASE("missing assets are errors naming the file") {
  RendererAssets a = testAssets();
  a.font_path = "/nonexistent/NoSuchFont.ttf";
  CHECK_THROWS_WITH_AS(Renderer(64, 36, a), doctest::Contains("/nonexistent/NoSuchFont.ttf"), std::runtime_error);
  a = testAssets();
  a.capsule_mesh_path = "/nonexistent/capsule.obj";
  CHECK_THROWS_WITH_AS(Renderer(64, 36, a), doctest::Contains("/nonexistent/capsule.obj"), std::runtime_error);
  CHECK_THROWS_AS(Renderer(0, 36, testAssets()), std::runtime_error);
}

// Every camera frames every shot its own way: the four modes give four different images of each
// shot, and none is the bare background. With $CHUTESIM_RENDER_TEST_OUT set the frames are also
// written there at 1280x720, as a gallery to look at (`test_render -tc="*camera modes*"`).
TEST_CASE("camera modes frame each shot differently; a gallery on request") {
  const char* env = std::getenv("CHUTESIM_RENDER_TEST_OUT");
  const int w = env ? 1280 : 320, h = env ? 720 : 180;
  Renderer r(w, h, testAssets());
  const std::pair<const char*, Snapshot> shots[] = {
      {"drogue", testSnapshot()}, {"apex_forward", apexForwardSnapshot()}, {"mains", mainClusterSnapshot()}};
  const std::pair<const char*, CameraMode> modes[] = {
      {"chase", CameraMode::kChase}, {"side", CameraMode::kSide}, {"wide", CameraMode::kWide},
      {"canopies", CameraMode::kCanopies}};
  const Snapshot empty = testSnapshot();
  r.beginFrame();
  r.drawView(empty, testLabel(), testCamera(), r.fullFrame(), ViewOptions{.hud = false, .parts = {.capsule = false, .canopies = false, .risers = false}});
  const std::vector<std::uint8_t> background = r.endFrame().rgba;
  for (const auto& [name, snap] : shots) {
    std::vector<std::vector<std::uint8_t>> images;
    for (const auto& [mode_name, mode] : modes) {
      CAPTURE(name);
      CAPTURE(mode_name);
      CameraSpec cam = testCamera();
      cam.mode = mode;
      r.beginFrame();
      r.drawView(snap, testLabel(), cam, r.fullFrame());
      const Image& image = r.endFrame();
      CHECK(image.rgba != background);
      for (const auto& other : images) CHECK(image.rgba != other);
      images.push_back(image.rgba);
      if (env) writePng(image, std::string(env) + "/gallery_" + name + "_" + mode_name + ".png");
    }
  }
  if (!env) return;
  r.beginFrame();
  CameraSpec wide = testCamera();
  wide.mode = CameraMode::kWide;
  r.drawView(mainClusterSnapshot(), testLabel(), wide, r.half(0));
  r.drawView(apexForwardSnapshot(), testLabel(), testCamera(), r.half(1));
  writePng(r.endFrame(), std::string(env) + "/gallery_side_by_side.png");
}

// The wide view of a main cluster shows the capsule a few pixels tall: a chase close-up of it is
// drawn at the view's right edge, inside a light frame, and nothing else of the view changes.
TEST_CASE("a capsule too small to read gets a close-up inset") {
  Renderer& r = sharedRenderer(640, 360);
  CameraSpec wide = testCamera();
  wide.mode = CameraMode::kWide;
  const Snapshot mains = mainClusterSnapshot();
  REQUIRE(capsuleViewFraction(mains, Renderer::cameraFor(mains, wide, r.fullFrame()), kTestCapsuleRadius_m) < kInsetBelowFraction);
  r.beginFrame();
  ViewOptions without;
  without.capsule_inset = false;
  r.drawView(mains, testLabel(), wide, r.fullFrame(), without);
  const std::vector<std::uint8_t> bare = r.endFrame().rgba;
  r.beginFrame();
  r.drawView(mains, testLabel(), wide, r.fullFrame());
  const Image& inset = r.endFrame();
  if (const char* dir = std::getenv("CHUTESIM_RENDER_TEST_OUT")) writePng(inset, std::string(dir) + "/inset.png");
  // The inset's box: 28 % of the height from 30 % down, at most 30 % of the width, at the right.
  const int ih = 101, iw = 162, margin = 5, ix = 640 - iw - margin, iy = 108;
  long changed_in = 0, changed_out = 0, frame_light = 0, capsule_grey = 0;
  for (int y = 0; y < 360; ++y) {
    for (int x = 0; x < 640; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * 640 + x) * 4;
      const bool differs = inset.rgba[i] != bare[i] || inset.rgba[i + 1] != bare[i + 1] || inset.rgba[i + 2] != bare[i + 2];
      const bool in_box = x >= ix - 2 && x < ix + iw + 2 && y >= iy - 2 && y < iy + ih + 2;
      (in_box ? changed_in : changed_out) += differs;
      const bool on_frame = in_box && (x < ix || x >= ix + iw || y < iy || y >= iy + ih);
      frame_light += on_frame && inset.rgba[i] > 220 && inset.rgba[i + 1] > 220 && inset.rgba[i + 2] > 220;
      // The capsule's grey sides, large in the close-up (the bare wide view has almost none there).
      const int lo = std::min({inset.rgba[i], inset.rgba[i + 1], inset.rgba[i + 2]});
      const int hi = std::max({inset.rgba[i], inset.rgba[i + 1], inset.rgba[i + 2]});
      capsule_grey += in_box && !on_frame && hi - lo < 18 && lo > 90;
    }
  }
  INFO("changed inside the inset " << changed_in << ", outside " << changed_out << ", light frame " << frame_light
                                   << ", capsule grey " << capsule_grey);
  CHECK(changed_out == 0);
  CHECK(changed_in > iw * ih / 2);
  CHECK(frame_light >= 2 * (iw + ih) * 2 * 9 / 10);  // the 2-px frame, all but its antialiased corners
  CHECK(capsule_grey > 300);
  // A capsule large in view (the chase camera) gets none.
  // (8.1 radii in a 45 deg view: 1 / (8.1 tan 22.5 deg) = 0.298 of the height)
  CHECK(capsuleViewFraction(mains, Renderer::cameraFor(mains, testCamera(), r.fullFrame()), kTestCapsuleRadius_m) > 0.25);
}

}  // namespace chutesim::render::test
