#include "render/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "render/edge_antialias.h"
#include "render/fp_environment_guard.h"
#include "render/gl_context.h"
#include "render/hud.h"
#include "render/scene_renderer.h"
#include "scene/mesh_asset.h"

namespace chutesim::render {
namespace {

void requireFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(std::string("cannot load ") + what + " '" + path + "': no such file");
  }
}

}  // namespace

struct Renderer::Impl {
  GlContext context;
  std::unique_ptr<SceneRenderer> scene;
  std::unique_ptr<Hud> hud;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;  // the multisampled target
  int samples = 0;
  bool edge_pass = false;
  EdgeAntialias edge;
  std::vector<EdgeArea> edge_areas;   // this frame's views and insets
  std::vector<std::uint8_t> keep;     // this frame's HUD, left as drawn by the edge pass
  std::vector<PixelRect> hud_rects;
  Image image;

  Impl(int width, int height, const RendererAssets& assets, const MeshAsset& mesh)
      : context(width, height), image(width, height) {
    scene = std::make_unique<SceneRenderer>(mesh);
    hud = std::make_unique<Hud>(assets.font_path, assets.bold_font_path);
    edge_pass = assets.antialias == Antialias::kEdge;
    // Multisampled offscreen target, resolved into framebuffer 0 (the OSMesa buffer) at endFrame.
    if (assets.antialias == Antialias::kMultisample && assets.msaa_samples > 1) {
      GLint max_samples = 0;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      samples = std::min(assets.msaa_samples, static_cast<int>(max_samples));
    }
    if (samples > 1) {
      glGenFramebuffers(1, &fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glGenRenderbuffers(1, &color_rb);
      glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
      glGenRenderbuffers(1, &depth_rb);
      glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        // Fall back to drawing straight into the OSMesa buffer.
        releaseTarget();
        samples = 0;
      }
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    if (samples <= 1) samples = 0;
  }

  // Marks the HUD's rectangles of a view at (x0, y0) in `keep`, one pixel wider all round, so that
  // no pixel the edge pass changes reads a HUD pixel as its neighbour.
  void keepHud(int x0, int y0, int width, int height) {
    for (const PixelRect& r : hud_rects) {
      const int xa = std::max(x0 + r.x0 - 1, 0), xb = std::min(x0 + r.x1 + 1, width);
      const int ya = std::max(y0 + r.y0 - 1, 0), yb = std::min(y0 + r.y1 + 1, height);
      for (int y = ya; y < yb; ++y) {
        std::fill(keep.begin() + static_cast<std::ptrdiff_t>(y) * width + xa,
                  keep.begin() + static_cast<std::ptrdiff_t>(y) * width + std::max(xa, xb), std::uint8_t{1});
      }
    }
  }

  void releaseTarget() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (color_rb) glDeleteRenderbuffers(1, &color_rb);
    if (depth_rb) glDeleteRenderbuffers(1, &depth_rb);
    fbo = color_rb = depth_rb = 0;
  }

  ~Impl() {
    context.makeCurrent();
    releaseTarget();
    hud.reset();
    scene.reset();
  }
};

Renderer::Renderer(int width, int height, const RendererAssets& assets) {
  requireFile(assets.capsule_mesh_path, "capsule mesh");
  requireFile(assets.font_path, "font");
  requireFile(assets.bold_font_path, "font");
  const MeshAsset mesh =
      loadMesh(assets.capsule_mesh_path, SourceLoc{assets.capsule_mesh_path, 0, "mesh"}, assets.capsule_mesh_placement);
  for (const MeshZone& z : mesh.zones) m_mesh_vertices.insert(m_mesh_vertices.end(), z.vertices.begin(), z.vertices.end());
  FpEnvironmentGuard fp;
  m_impl = std::make_unique<Impl>(width, height, assets, mesh);
}

double Renderer::capsuleRadius(const Vec3& cg_m) const {
  double r2 = 0;
  for (const Vec3& v : m_mesh_vertices) r2 = std::max(r2, (v - cg_m).squaredNorm());
  return std::sqrt(r2);
}

Renderer::~Renderer() {
  FpEnvironmentGuard fp;
  m_impl.reset();
}

int Renderer::width() const { return m_impl->context.width(); }
int Renderer::height() const { return m_impl->context.height(); }

Viewport Renderer::half(int index) const {
  const int w = width() / 2;
  return index == 0 ? Viewport{0, 0, w, height()} : Viewport{w, 0, width() - w, height()};
}

std::string Renderer::glDescription() const {
  FpEnvironmentGuard fp;
  m_impl->context.makeCurrent();
  return m_impl->context.description();
}

int Renderer::msaaSamples() const { return m_impl->samples; }

Antialias Renderer::antialias() const {
  return m_impl->edge_pass ? Antialias::kEdge : m_impl->samples > 1 ? Antialias::kMultisample : Antialias::kNone;
}

CameraPose Renderer::cameraFor(const Snapshot& snapshot, const CameraSpec& camera, const Viewport& viewport) {
  return placeCamera(snapshot, camera, viewport.aspect());
}

void Renderer::beginFrame() {
  FpEnvironmentGuard fp;
  Impl& im = *m_impl;
  im.context.makeCurrent();
  glViewport(0, 0, width(), height());
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  im.edge_areas.clear();
  if (im.edge_pass) im.keep.assign(static_cast<std::size_t>(width()) * height(), 0);
}

namespace {

// The inset's chase camera, closer than the chase view's 8.1 capsule radii: the capsule fills about
// half of it.
constexpr double kInsetChaseDistance_R = 5.2;

// Whether the view shows the capsule too small to read, and is large enough to hold an inset.
bool showsSmallCapsule(const Snapshot& snapshot, const CameraPose& pose, double capsule_radius_m, int view_height_px) {
  if (view_height_px < 200) return false;
  const double f = capsuleViewFraction(snapshot, pose, capsule_radius_m);
  return f > 0 && f < kInsetBelowFraction;
}

}  // namespace

void Renderer::drawView(const Snapshot& snapshot, const RunLabel& label, const CameraSpec& camera,
                        const Viewport& viewport, const ViewOptions& options) {
  // Clip the viewport to the frame; nothing to draw if it is empty.
  const int x0 = std::clamp(viewport.x, 0, width()), y0 = std::clamp(viewport.y, 0, height());
  const int x1 = std::clamp(viewport.x + viewport.width, 0, width());
  const int y1 = std::clamp(viewport.y + viewport.height, 0, height());
  if (x1 <= x0 || y1 <= y0) return;
  FpEnvironmentGuard fp;
  Impl& im = *m_impl;
  const int w = x1 - x0, h = y1 - y0;
  const int gl_y = height() - y1;  // GL counts rows from the bottom
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glViewport(x0, gl_y, w, h);
  glScissor(x0, gl_y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  const CameraPose pose = placeCamera(snapshot, camera, static_cast<double>(w) / h);
  im.scene->draw(snapshot, pose, x0, gl_y, w, h, label.tension_full_scale_N, options.parts);
  // The edge pass takes the view as a picture of its own (and an inset as another, a hole in it).
  if (im.edge_pass) im.edge_areas.push_back(EdgeArea{PixelRect{x0, y0, x1, y1}, {}});
  if (options.capsule_inset && showsSmallCapsule(snapshot, pose, camera.capsule_radius_m, h)) {
    // The inset: 28 % of the view's height, below the HUD's dial and above its legend, in a light
    // frame two pixels wide (a scissored clear), the chase camera inside.
    const int ih = static_cast<int>(std::lround(0.28 * h));
    const int iw = std::min(static_cast<int>(std::lround(0.30 * w)), static_cast<int>(std::lround(1.6 * ih)));
    const int margin = std::max(2, static_cast<int>(std::lround(0.015 * h)));
    const int ix = x0 + w - iw - margin, iy = y0 + static_cast<int>(std::lround(0.30 * h));
    const int border = 2;
    const int gl_iy = height() - (iy + ih);
    glViewport(ix - border, gl_iy - border, iw + 2 * border, ih + 2 * border);
    glScissor(ix - border, gl_iy - border, iw + 2 * border, ih + 2 * border);
    glClearColor(0.92f, 0.92f, 0.92f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0, 0, 0, 1);
    glViewport(ix, gl_iy, iw, ih);
    glScissor(ix, gl_iy, iw, ih);
    glClear(GL_DEPTH_BUFFER_BIT);
    CameraSpec chase;
    chase.capsule_radius_m = camera.capsule_radius_m;
    chase.distance_m = kInsetChaseDistance_R * camera.capsule_radius_m;
    const CameraPose close = placeCamera(snapshot, chase, static_cast<double>(iw) / ih);
    im.scene->draw(snapshot, close, ix, gl_iy, iw, ih, label.tension_full_scale_N, options.parts);
    if (im.edge_pass) {
      const PixelRect box{ix - border, iy - border, ix + iw + border, iy + ih + border};
      // The hole a pixel wider all round: no pixel of the view around it blends with its frame.
      im.edge_areas.back().holes.push_back(PixelRect{box.x0 - 1, box.y0 - 1, box.x1 + 1, box.y1 + 1});
      im.edge_areas.push_back(EdgeArea{box, {}});
    }
  }
  // The HUD last, over the finished view (the inset sits clear of it). The edge pass leaves it as
  // drawn: its text keeps the font's own antialiasing.
  glViewport(x0, gl_y, w, h);
  glScissor(x0, gl_y, w, h);
  if (options.hud) {
    im.hud_rects.clear();
    im.hud->draw(snapshot, label, w, h, im.edge_pass ? &im.hud_rects : nullptr);
    if (im.edge_pass) im.keepHud(x0, y0, width(), height());
  }
  glDisable(GL_SCISSOR_TEST);
}

const Image& Renderer::endFrame() {
  FpEnvironmentGuard fp;
  Impl& im = *m_impl;
  const int w = width(), h = height();
  if (im.fbo) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, im.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glFinish();
  // OSMesa's buffer is bottom-up; the image is top-down, opaque.
  const auto& buffer = im.context.buffer();
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {
    std::memcpy(&im.image.rgba[static_cast<std::size_t>(y) * row], &buffer[static_cast<std::size_t>(h - 1 - y) * row],
                row);
  }
  for (std::size_t i = 3; i < im.image.rgba.size(); i += 4) im.image.rgba[i] = 255;
  if (im.edge_pass) im.edge.apply(im.image, im.edge_areas, im.keep);
  return im.image;
}

}  // namespace chutesim::render
