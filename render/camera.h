#pragma once
// Camera modes and their placement: a pure function of one snapshot (no state carried between
// frames), so any frame of a run can be rendered alone.
#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string_view>

#include "core/vec.h"
#include "snapshot/snapshot.h"

namespace chutesim::render {

enum class CameraMode {
  kChase,  // behind the capsule's horizontal air-relative velocity and above it, capsule large in view
  kSide,   // from the south looking north (a fixed world direction), following the capsule's position
  kWide,   // frames the capsule and every attached canopy (their bounding sphere)
  kCanopies,  // from below and beside the capsule, looking up its risers: the capsule near and large
              // at the bottom of the view, the attached canopies above it (chase when none is out)
};

// The modes by their command-line names, in the order the help lists them.
struct CameraModeName {
  const char* name;
  CameraMode mode;
};
inline constexpr CameraModeName kCameraModeNames[] = {
    {"chase", CameraMode::kChase}, {"side", CameraMode::kSide}, {"wide", CameraMode::kWide},
    {"canopies", CameraMode::kCanopies}};

// The mode of a command-line name, or nothing.
inline std::optional<CameraMode> cameraModeNamed(std::string_view name) {
  for (const CameraModeName& m : kCameraModeNames) {
    if (name == m.name) return m.mode;
  }
  return std::nullopt;
}

struct CameraSpec {
  CameraMode mode = CameraMode::kChase;
  // The radius of the sphere about the CG that holds the capsule (m), from its mesh (issue 18: the
  // distances follow the vehicle). Required: placeCamera refuses a spec without it.
  double capsule_radius_m = std::numeric_limits<double>::quiet_NaN();
  double fov_deg = 45;                  // vertical field of view (canopies: the least, widened to fit)
  std::optional<double> distance_m;     // eye to target; default by mode, in capsule radii R (chase
                                        // 8.1 R, side 22 R, wide: fitted; canopies: eye to capsule, 7 R)
  std::optional<double> elevation_deg;  // eye above the target's horizontal plane; default by mode
};

// A rectangle of the frame in pixels, origin at the frame's top-left corner.
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  double aspect() const { return height > 0 ? static_cast<double>(width) / height : 1.0; }
};

struct CameraPose {
  Vec3 eye_m = Vec3::Zero();
  Vec3 target_m = Vec3::UnitY();
  Vec3 up = Vec3::UnitZ();
  double fov_y_rad = 45 * kDegToRad;
  double aspect = 16.0 / 9.0;
  double near_m = 0.3;
  double far_m = 50000;
};

// Places the camera of `spec` for `snapshot` in a view of width/height `aspect`; std::invalid_argument
// when the spec has no capsule radius.
CameraPose placeCamera(const Snapshot& snapshot, const CameraSpec& spec, double aspect);

// The capsule's apparent diameter (its bounding sphere) as a fraction of the view's height; 0 when
// it is behind the eye. The wide view of a main cluster shows it a few pixels tall (issue 17).
double capsuleViewFraction(const Snapshot& snapshot, const CameraPose& pose, double capsule_radius_m);

// The view matrix relative to the eye (the eye is the origin: world positions are given as
// world - eye, which keeps float precision far from the world origin), and the projection (GL clip).
Eigen::Matrix4d viewRotation(const CameraPose& pose);
Eigen::Matrix4d projection(const CameraPose& pose);

// Where `world_m` lands in `viewport` (pixels, top-down, frame coordinates), or nothing if it is
// behind the eye.
std::optional<Eigen::Vector2d> projectToPixel(const CameraPose& pose, const Viewport& viewport, const Vec3& world_m);

// The capsule's air-relative velocity direction in world axes, from alpha and beta (core/air_angles.h):
// down when the airspeed is too small to tell.
Vec3 capsuleVelocityDirection(const Snapshot& snapshot);

}  // namespace chutesim::render
