#pragma once
// The offscreen renderer: snapshots in, RGBA frames out. One frame holds one or more views (e.g.
// two runs side by side), each a snapshot seen by a camera, with its HUD:
//
//   Renderer r(1280, 720, assets);
//   r.beginFrame();
//   r.drawView(snapshot, label, CameraSpec{CameraMode::kChase}, r.fullFrame());
//   const Image& frame = r.endFrame();   // top-down RGBA8, valid until the next endFrame
//
// OSMesa (llvmpipe) 3.3 core profile; antialiased by a pass over the read-back frame
// (edge_antialias.h), or by multisampling resolved into the OSMesa buffer, or not at all. No GL or FreeType
// in this header. Every method saves the caller's floating-point environment and restores it, so
// exceptions Mesa raises internally never trap the caller.
#include <memory>
#include <string>
#include <vector>

#include "render/antialias.h"
#include "render/camera.h"
#include "render/font_atlas.h"
#include "render/image.h"
#include "render/run_label.h"
#include "render/scene_parts.h"
#include "scene/mesh_placement.h"
#include "snapshot/snapshot.h"

namespace chutesim::render {

// What a view draws: the HUD and the bodies (all of it by default).
struct ViewOptions {
  bool hud = true;
  SceneParts parts;
  // A chase close-up of the capsule, framed at the view's right edge, when the camera shows it
  // smaller than kInsetBelowFraction of the view's height (the wide view of a main cluster; issue 17).
  bool capsule_inset = true;
};
inline constexpr double kInsetBelowFraction = 0.08;

struct RendererAssets {
  std::string capsule_mesh_path;                  // e.g. <source>/assets/mesh/capsule.obj (required)
  MeshPlacement capsule_mesh_placement;           // its coordinates in the structural frame (<mesh>)
  std::string font_path = kDefaultFontPath;       // HUD text
  std::string bold_font_path = kDefaultBoldFontPath;
  Antialias antialias = Antialias::kEdge;
  int msaa_samples = 4;                           // with kMultisample; 0 or 1 renders without it
};

class Renderer {
 public:
  // Loads the mesh and fonts and creates the context; a missing file is a std::runtime_error naming
  // it, a context that cannot be created a std::runtime_error saying so.
  Renderer(int width, int height, const RendererAssets& assets);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;
  Viewport fullFrame() const { return Viewport{0, 0, width(), height()}; }
  // Left or right half of the frame, for two runs side by side.
  Viewport half(int index) const;

  // Starts a frame (clears it to black).
  void beginFrame();
  // Draws `snapshot` seen by `camera` and its HUD into `viewport` (frame pixels, top-left origin).
  void drawView(const Snapshot& snapshot, const RunLabel& label, const CameraSpec& camera, const Viewport& viewport,
                const ViewOptions& options = {});
  // Finishes the frame: the image is top-down RGBA8 and stays valid until the next endFrame.
  const Image& endFrame();

  // The camera drawView uses for a snapshot in a viewport (for overlays and tests).
  static CameraPose cameraFor(const Snapshot& snapshot, const CameraSpec& camera, const Viewport& viewport);
  // The radius of the sphere about `cg_m` (structural frame) that holds the capsule's mesh: what
  // CameraSpec::capsule_radius_m wants.
  double capsuleRadius(const Vec3& cg_m) const;
  // "renderer / version" of the GL implementation, the MSAA samples in use (0 without), and the
  // antialiasing in use (kNone if the one asked for could not be set up).
  std::string glDescription() const;
  int msaaSamples() const;
  Antialias antialias() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  std::vector<Vec3> m_mesh_vertices;  // structural frame, m
};

}  // namespace chutesim::render
