#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "core/air_angles.h"
#include "render/canopy_pose.h"

namespace chutesim::render {
namespace {

constexpr double kCapsuleRadius_m = 3.3;   // a sphere about the CG holding the whole capsule
constexpr double kChaseDistance_m = 22;    // the capsule (5 m) fills about a third of a 45 deg view
constexpr double kChaseElevation_deg = 18;
constexpr double kSideDistance_m = 60;
constexpr double kSideElevation_deg = 4;
constexpr double kWideElevation_deg = 12;
constexpr double kWideAzimuthFromSouth_deg = 25;  // a little west of south, so mains do not line up

// Unit horizontal direction the eye is placed against (the eye sits at -heading from the target).
Vec3 chaseHeading(const Snapshot& snapshot) {
  const Vec3 v = capsuleVelocityDirection(snapshot);
  // A small northward bias keeps the heading defined (and continuous) in a vertical descent.
  Vec3 h(v.x(), v.y(), 0.0);
  h += 0.02 * Vec3::UnitY();
  const double n = h.norm();
  return n > 1e-9 ? Vec3(h / n) : Vec3(Vec3::UnitY());
}

Vec3 eyeOffset(const Vec3& heading, double elevation_deg, double distance_m) {
  const double el = elevation_deg * kDegToRad;
  return distance_m * (-heading * std::cos(el) + Vec3::UnitZ() * std::sin(el));
}

}  // namespace

Vec3 capsuleVelocityDirection(const Snapshot& snapshot) {
  if (!(snapshot.airspeed_mps > 0.5)) return -Vec3::UnitZ();
  const Vec3 body = freestreamDirection(snapshot.alpha_deg * kDegToRad, snapshot.beta_deg * kDegToRad);
  const Vec3 world = snapshot.capsule_attitude.normalized() * body;
  const double n = world.norm();
  return n > 1e-9 ? Vec3(world / n) : Vec3(-Vec3::UnitZ());
}

CameraPose placeCamera(const Snapshot& snapshot, const CameraSpec& spec, double aspect) {
  CameraPose pose;
  pose.fov_y_rad = std::clamp(spec.fov_deg, 5.0, 120.0) * kDegToRad;
  pose.aspect = aspect > 0 ? aspect : 1.0;
  const Vec3& capsule = snapshot.capsule_position_m;

  switch (spec.mode) {
    case CameraMode::kChase: {
      const double d = spec.distance_m.value_or(kChaseDistance_m);
      pose.target_m = capsule;
      pose.eye_m = capsule + eyeOffset(chaseHeading(snapshot), spec.elevation_deg.value_or(kChaseElevation_deg), d);
      break;
    }
    case CameraMode::kSide: {
      const double d = spec.distance_m.value_or(kSideDistance_m);
      pose.target_m = capsule;
      pose.eye_m = capsule + eyeOffset(Vec3::UnitY(), spec.elevation_deg.value_or(kSideElevation_deg), d);
      break;
    }
    case CameraMode::kWide: {
      // Bounding box of the spheres around the capsule, attached canopies and riser ends, then the
      // sphere about its centre holding them all.
      struct Ball {
        Vec3 c;
        double r;
      };
      std::vector<Ball> balls{{capsule, kCapsuleRadius_m}};
      for (const auto& canopy : snapshot.canopies) {
        if (canopy.released) continue;  // cut away: it drifts off and is not part of the cluster
        const CanopyPose cp = canopyPose(canopy, snapshot);
        if (cp.visible) balls.push_back({cp.boundCentre(), cp.boundRadius()});
      }
      for (const auto& r : snapshot.risers) {
        if (!r.active) continue;
        balls.push_back({r.end_a_m, 0.0});
        balls.push_back({r.end_b_m, 0.0});
      }
      Vec3 lo = balls[0].c, hi = balls[0].c;
      for (const auto& b : balls) {
        lo = lo.cwiseMin(b.c - Vec3::Constant(b.r));
        hi = hi.cwiseMax(b.c + Vec3::Constant(b.r));
      }
      const Vec3 centre = 0.5 * (lo + hi);
      double radius = 1.0;
      for (const auto& b : balls) radius = std::max(radius, (b.c - centre).norm() + b.r);
      const double half_fov = 0.5 * std::min(pose.fov_y_rad, 2.0 * std::atan(std::tan(0.5 * pose.fov_y_rad) * pose.aspect));
      const double d = spec.distance_m.value_or(1.08 * radius / std::sin(half_fov));
      const double az = kWideAzimuthFromSouth_deg * kDegToRad;
      const Vec3 heading(std::sin(az), std::cos(az), 0.0);  // eye is south-south-west of the centre
      pose.target_m = centre;
      pose.eye_m = centre + eyeOffset(heading, spec.elevation_deg.value_or(kWideElevation_deg), d);
      pose.near_m = std::clamp(0.5 * (d - radius), 0.3, 50.0);
      break;
    }
  }
  // Fixed far plane: the sea and sky are drawn by ray in the background pass, so depth only has to
  // hold the bodies; 24-bit depth with near 0.3 m resolves about 2 cm at 300 m.
  pose.far_m = std::max(50000.0, 4.0 * (pose.target_m - pose.eye_m).norm());
  const Vec3 f = pose.target_m - pose.eye_m;
  if (f.norm() > 0 && std::abs(f.normalized().z()) > 0.999) pose.up = Vec3::UnitY();
  return pose;
}

Eigen::Matrix4d viewRotation(const CameraPose& pose) {
  Vec3 f = pose.target_m - pose.eye_m;
  f = f.norm() > 1e-12 ? Vec3(f.normalized()) : Vec3(Vec3::UnitY());
  Vec3 s = f.cross(pose.up);
  if (s.norm() < 1e-9) s = f.cross(Vec3::UnitY());
  if (s.norm() < 1e-9) s = f.cross(Vec3::UnitX());
  s.normalize();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  return m;
}

Eigen::Matrix4d projection(const CameraPose& pose) {
  const double t = 1.0 / std::tan(0.5 * pose.fov_y_rad);
  const double n = pose.near_m, f = pose.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / pose.aspect;
  p(1, 1) = t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> projectToPixel(const CameraPose& pose, const Viewport& viewport, const Vec3& world_m) {
  const Vec3 rel = world_m - pose.eye_m;
  const Eigen::Vector4d clip = projection(pose) * viewRotation(pose) * Eigen::Vector4d(rel.x(), rel.y(), rel.z(), 1.0);
  if (clip.w() <= 1e-9) return std::nullopt;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return Eigen::Vector2d(viewport.x + (0.5 * nx + 0.5) * viewport.width,
                         viewport.y + (0.5 - 0.5 * ny) * viewport.height);
}

}  // namespace chutesim::render
