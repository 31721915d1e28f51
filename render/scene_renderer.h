#pragma once
// The 3D part of one view: sky and sea (by ray, in a background pass), the capsule, the canopies
// (gored domes, suspension lines, packed bags) and the risers. GL objects live in the .cpp; the
// meshes are uploaded once. Positions are sent relative to the eye so floats keep their precision.
#include <memory>

#include "render/camera.h"
#include "snapshot/snapshot.h"
#include "scene/mesh_asset.h"
#include "render/scene_parts.h"

namespace chutesim::render {

class SceneRenderer {
 public:
  // Needs a current GL context; uploads the capsule and the unit canopy meshes.
  explicit SceneRenderer(const MeshAsset& capsule);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws into the current GL viewport, a view of `view_width` x `view_height` px whose lower-left
  // corner is at (`gl_x`, `gl_y`) in GL (bottom-up) framebuffer pixels.
  // Riser colours reach red at `tension_full_scale_N`.
  void draw(const Snapshot& snapshot, const CameraPose& camera, int gl_x, int gl_y, int view_width, int view_height,
            double tension_full_scale_N, const SceneParts& parts = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace chutesim::render
