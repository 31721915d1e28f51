// The edge antialiasing pass (render/edge_antialias.h): it leaves what has no edge exactly as drawn,
// moves the edges toward their true coverage (the reference: the same view drawn at four times the
// size with 4x multisampling and averaged down, 64 samples per pixel), and keeps each view to
// itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "render_fixture.h"

namespace chutesim::render::test {
namespace {

constexpr int kW = 320, kH = 180;
constexpr int kReferenceScale = 4;

RendererAssets assetsWith(Antialias mode) {
  RendererAssets a = testAssets();
  a.antialias = mode;
  a.msaa_samples = 4;
  return a;
}

// Renderers live in the test cases, not in statics: an OSMesa context destroyed by an exit handler
// can find Mesa's state already gone.
std::unique_ptr<Renderer> rendererWith(Antialias mode, int width = kW, int height = kH) {
  return std::make_unique<Renderer>(width, height, assetsWith(mode));
}

// The capsule and the canopy without the HUD (drawn after the pass, the same in every mode) and
// without the risers (drawn a whole number of pixels wide, so not the same at every size).
ViewOptions bodiesOnly() {
  ViewOptions o;
  o.hud = false;
  o.capsule_inset = false;
  o.parts.risers = false;
  return o;
}

Image drawn(Renderer& r, const Snapshot& s) {
  r.beginFrame();
  r.drawView(s, testLabel(), testCamera(), r.fullFrame(), bodiesOnly());
  return r.endFrame();
}

Image sceneImage(Antialias mode, const Snapshot& s) { return drawn(*rendererWith(mode), s); }

// The coverage reference: kReferenceScale times the size, 4x multisampled, box-averaged down.
Image referenceImage(const Snapshot& s) {
  const Image fine = drawn(*rendererWith(Antialias::kMultisample, kW * kReferenceScale, kH * kReferenceScale), s);
  Image out(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int v = 0; v < kReferenceScale; ++v) {
          for (int u = 0; u < kReferenceScale; ++u) sum += fine.pixel(x * kReferenceScale + u, y * kReferenceScale + v)[c];
        }
        out.rgba[(static_cast<std::size_t>(y) * kW + x) * 4 + c] =
            static_cast<std::uint8_t>((sum + kReferenceScale * kReferenceScale / 2) / (kReferenceScale * kReferenceScale));
      }
    }
  }
  return out;
}

double luma(const Image& im, int x, int y) {
  const auto* p = im.pixel(x, y);
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

// The luma range over the pixel and its eight neighbours (inside the frame).
double localRange(const Image& im, int x, int y) {
  double lo = 1e9, hi = -1e9;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = std::clamp(x + dx, 0, kW - 1), v = std::clamp(y + dy, 0, kH - 1);
      lo = std::min(lo, luma(im, u, v));
      hi = std::max(hi, luma(im, u, v));
    }
  }
  return hi - lo;
}

double channelDistance(const Image& a, const Image& b, int x, int y) {
  double d = 0;
  for (int c = 0; c < 3; ++c) d += std::abs(double(a.pixel(x, y)[c]) - double(b.pixel(x, y)[c]));
  return d;
}

}  // namespace

TEST_CASE("edge pass: each renderer reports the antialiasing it set up") {
  CHECK(rendererWith(Antialias::kEdge)->antialias() == Antialias::kEdge);
  CHECK(rendererWith(Antialias::kNone)->antialias() == Antialias::kNone);
  CHECK(rendererWith(Antialias::kNone)->msaaSamples() == 0);
  const std::unique_ptr<Renderer> multisampled = rendererWith(Antialias::kMultisample);
  CHECK(multisampled->antialias() == Antialias::kMultisample);
  CHECK(multisampled->msaaSamples() == 4);
}

TEST_CASE("edge pass: no edge, no change; on edges, closer to the true coverage") {
  // Squared distances to the coverage reference over the hard-edge pixels of both shots.
  long edges = 0;
  double none_off = 0, edge_off = 0, msaa_off = 0;
  for (const Snapshot& s : {testSnapshot(), apexForwardSnapshot()}) {
    const Image none = sceneImage(Antialias::kNone, s);
    const Image edge = sceneImage(Antialias::kEdge, s);
    const Image msaa = sceneImage(Antialias::kMultisample, s);
    const Image truth = referenceImage(s);
    long flat = 0, flat_changed = 0, shot_edges = 0, edge_changed = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const double range = localRange(none, x, y);
        const bool changed = channelDistance(edge, none, x, y) > 0;
        // The pass acts only where its local luma range (pixel and its four neighbours) reaches
        // 1/12 of full scale; below 0.08 over all nine pixels the pixel must come out as drawn.
        if (range < 0.08 * 255) {
          ++flat;
          flat_changed += changed;
        } else if (range > 0.25 * 255) {
          ++shot_edges;
          edge_changed += changed;
          none_off += std::pow(channelDistance(none, truth, x, y), 2);
          edge_off += std::pow(channelDistance(edge, truth, x, y), 2);
          msaa_off += std::pow(channelDistance(msaa, truth, x, y), 2);
        }
      }
    }
    MESSAGE("flat pixels " << flat << " (changed " << flat_changed << "), hard-edge pixels " << shot_edges
                           << " (changed " << edge_changed << ")");
    CHECK(flat > kW * kH / 2);  // most of the frame is sky and sea
    CHECK(flat_changed == 0);
    REQUIRE(shot_edges > 100);  // the capsule's outline and the canopy
    CHECK(edge_changed > shot_edges / 2);
    edges += shot_edges;
  }
  const double n = static_cast<double>(edges);
  const double none_rms = std::sqrt(none_off / n), edge_rms = std::sqrt(edge_off / n), msaa_rms = std::sqrt(msaa_off / n);
  MESSAGE("rms distance to the coverage reference on " << edges << " hard-edge pixels: none " << none_rms
                                                       << ", edge pass " << edge_rms << ", 4x MSAA " << msaa_rms);
  // The pass takes a clear part of the way from hard edges to coverage. Measured: 0.61 of the hard
  // edges' rms here, 0.63 and 0.68 on the 1280x720 stills of docs/rendering.md. 0.75 separates it
  // from a pass without the search for the edge's ends (FXAA's console variant, tried first:
  // 0.87-0.90 on those stills), and from no pass at all (1).
  CHECK(edge_rms < 0.75 * none_rms);
  // Multisampling stays the more faithful (what `--antialias msaa` is for).
  CHECK(msaa_rms < edge_rms);
}

TEST_CASE("edge pass: two views side by side do not blend across their border") {
  const std::unique_ptr<Renderer> renderer = rendererWith(Antialias::kEdge);
  Renderer& r = *renderer;
  ViewOptions o;
  o.hud = false;
  const auto frame = [&](const Snapshot& right) {
    r.beginFrame();
    r.drawView(testSnapshot(), testLabel(), testCamera(), r.half(0), o);
    r.drawView(right, testLabel(), testCamera(CameraMode::kSide), r.half(1), o);
    return r.endFrame();
  };
  const Image a = frame(testSnapshot());
  const Image b = frame(apexForwardSnapshot());
  long left_differs = 0, right_differs = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) (x < kW / 2 ? left_differs : right_differs) += channelDistance(a, b, x, y) > 0;
  }
  INFO("pixels that differ: left " << left_differs << ", right " << right_differs);
  CHECK(right_differs > 100);  // the right view did change
  CHECK(left_differs == 0);    // and nothing of it reached the left
}

}  // namespace chutesim::render::test

namespace chutesim::render::test {

TEST_CASE("edge pass: the HUD, drawn after it, is left as drawn") {
  const std::unique_ptr<Renderer> none = rendererWith(Antialias::kNone), edge = rendererWith(Antialias::kEdge);
  const auto frame = [](Renderer& r, bool hud) {
    r.beginFrame();
    ViewOptions o;
    o.hud = hud;
    r.drawView(apexForwardSnapshot(), testLabel(), testCamera(), r.fullFrame(), o);
    return r.endFrame();
  };
  const Image bare = frame(*none, false), with_hud = frame(*none, true), edge_hud = frame(*edge, true);
  long hud_pixels = 0, hud_changed = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (channelDistance(with_hud, bare, x, y) == 0) continue;  // not the HUD's
      ++hud_pixels;
      hud_changed += channelDistance(edge_hud, with_hud, x, y) > 0;
    }
  }
  INFO("HUD pixels " << hud_pixels << ", changed by the edge pass " << hud_changed);
  CHECK(hud_pixels > 2000);  // panels, text, the dial and the apex-forward warning
  CHECK(hud_changed == 0);
}

}  // namespace chutesim::render::test
