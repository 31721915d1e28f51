#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/air_angles.h"
#include "render/canopy_pose.h"

namespace chutesim::render {
namespace {

// Distances in capsule radii R (CameraSpec::capsule_radius_m, the sphere about the CG holding the
// capsule), so that every capsule is framed alike.
constexpr double kChaseDistance_R = 8.1;     // the capsule fills about a third of a 45 deg view
constexpr double kChaseElevation_deg = 18;
constexpr double kSideDistance_R = 22;
constexpr double kSideElevation_deg = 4;
constexpr double kWideElevation_deg = 12;
constexpr double kWideAzimuthFromSouth_deg = 25;  // a little west of south, so mains do not line up
constexpr double kFramingMargin = 1.2;            // the capsule's sphere, widened for framing
// The canopies view: the eye 7 R from the capsule (it then fills about a quarter of the view's
// height), 0.45 of it back down the risers and 0.89 of it to the side (27 deg below the capsule as
// seen along the risers), so the risers run up the view and the capsule shows its side.
constexpr double kCanopiesDistance_R = 7;
constexpr double kCanopiesBack = 0.45, kCanopiesSide = 0.89;
constexpr double kCanopiesMaxFov_deg = 110;

struct Ball {
  Vec3 c;
  double r;
};

// The sphere about the centre of the balls' bounding box that holds them all.
Ball enclosing(const std::vector<Ball>& balls) {
  Vec3 lo = balls[0].c, hi = balls[0].c;
  for (const auto& b : balls) {
    lo = lo.cwiseMin(b.c - Vec3::Constant(b.r));
    hi = hi.cwiseMax(b.c + Vec3::Constant(b.r));
  }
  const Vec3 centre = 0.5 * (lo + hi);
  double radius = 1.0;
  for (const auto& b : balls) radius = std::max(radius, (b.c - centre).norm() + b.r);
  return {centre, radius};
}

// The bounding spheres of the canopies still attached (one cut away drifts off: not of the cluster).
std::vector<Ball> attachedCanopies(const Snapshot& snapshot) {
  std::vector<Ball> balls;
  for (const auto& canopy : snapshot.canopies) {
    if (canopy.released) continue;
    const CanopyPose cp = canopyPose(canopy, snapshot);
    if (cp.visible) balls.push_back({cp.boundCentre(), cp.boundRadius()});
  }
  return balls;
}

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

// The canopies view (see CameraMode::kCanopies): the view's vertical runs from the capsule, at its
// bottom, to the canopies; the field of view widens from spec.fov_deg until both fit, canopies'
// width included. False (and the pose untouched) when no canopy is out.
bool placeCanopiesCamera(const Snapshot& snapshot, const CameraSpec& spec, CameraPose& pose) {
  const std::vector<Ball> canopies = attachedCanopies(snapshot);
  if (canopies.empty()) return false;
  const Ball cluster = enclosing(canopies);
  const Vec3& capsule = snapshot.capsule_position_m;
  const Vec3 to = cluster.c - capsule;
  if (to.norm() < 1e-6) return false;
  const Vec3 u = to.normalized();
  // Seen from across the canopies' spread (the centre to the farthest canopy, across the risers),
  // so two drogues stand side by side rather than one behind the other.
  Vec3 spread = Vec3::Zero();
  for (const Ball& b : canopies) {
    Vec3 s = b.c - cluster.c;
    s -= s.dot(u) * u;
    if (s.norm() > spread.norm()) spread = s;
  }
  Vec3 side = spread.norm() > 0.5 ? Vec3(u.cross(spread)) : Vec3(u.cross(Vec3::UnitZ()));
  if (side.norm() < 1e-6) side = u.cross(chaseHeading(snapshot));
  if (side.norm() < 1e-6) side = u.cross(Vec3::UnitX());
  side.normalize();
  const double d = spec.distance_m.value_or(kCanopiesDistance_R * spec.capsule_radius_m);
  pose.eye_m = capsule - kCanopiesBack * d * u + kCanopiesSide * d * side;
  const Vec3 a = (capsule - pose.eye_m).normalized(), b = (cluster.c - pose.eye_m).normalized();
  const double ang_c = std::asin(std::min(1.0, kFramingMargin * spec.capsule_radius_m / (capsule - pose.eye_m).norm()));
  const double ang_g = std::asin(std::min(1.0, cluster.r / (cluster.c - pose.eye_m).norm()));
  const double theta = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  // Tall enough for capsule to canopies with a tenth to spare, wide enough for the canopies.
  const double max_fov = kCanopiesMaxFov_deg * kDegToRad;
  double fov = std::max(pose.fov_y_rad, 1.1 * (theta + ang_c + ang_g));
  fov = std::max(fov, 2.0 * std::atan(std::tan(std::min(1.05 * ang_g, 0.49 * kPi)) / pose.aspect));
  pose.fov_y_rad = std::min(fov, max_fov);
  // The view direction turned from the capsule toward the canopies, the capsule at the bottom.
  Vec3 n = b - a.dot(b) * a;
  n = n.norm() > 1e-9 ? Vec3(n.normalized()) : Vec3(Vec3::UnitZ());
  const double phi = std::max(0.0, 0.5 * pose.fov_y_rad - 1.05 * ang_c);
  const Vec3 f = std::cos(phi) * a + std::sin(phi) * n;
  pose.target_m = pose.eye_m + d * f;
  pose.up = -std::sin(phi) * a + std::cos(phi) * n;
  return true;
}

CameraPose placeCamera(const Snapshot& snapshot, const CameraSpec& spec, double aspect) {
  if (!std::isfinite(spec.capsule_radius_m) || spec.capsule_radius_m <= 0) {  // isfinite first: NaN < 0 would trap
    throw std::invalid_argument("camera: the capsule's radius is not known (CameraSpec::capsule_radius_m)");
  }
  CameraPose pose;
  pose.fov_y_rad = std::clamp(spec.fov_deg, 5.0, 120.0) * kDegToRad;
  pose.aspect = aspect > 0 ? aspect : 1.0;
  const Vec3& capsule = snapshot.capsule_position_m;

  switch (spec.mode) {
    case CameraMode::kSide: {
      const double d = spec.distance_m.value_or(kSideDistance_R * spec.capsule_radius_m);
      pose.target_m = capsule;
      pose.eye_m = capsule + eyeOffset(Vec3::UnitY(), spec.elevation_deg.value_or(kSideElevation_deg), d);
      break;
    }
    case CameraMode::kCanopies:
      if (placeCanopiesCamera(snapshot, spec, pose)) break;
      [[fallthrough]];  // no canopy out yet: the chase view
    case CameraMode::kChase: {
      const double d = spec.distance_m.value_or(kChaseDistance_R * spec.capsule_radius_m);
      pose.target_m = capsule;
      pose.eye_m = capsule + eyeOffset(chaseHeading(snapshot), spec.elevation_deg.value_or(kChaseElevation_deg), d);
      break;
    }
    case CameraMode::kWide: {
      // The sphere holding the capsule, the attached canopies and the riser ends.
      std::vector<Ball> balls{{capsule, kFramingMargin * spec.capsule_radius_m}};
      for (const Ball& b : attachedCanopies(snapshot)) balls.push_back(b);
      for (const auto& r : snapshot.risers) {
        if (!r.active) continue;
        balls.push_back({r.end_a_m, 0.0});
        balls.push_back({r.end_b_m, 0.0});
      }
      const auto [centre, radius] = enclosing(balls);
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
  if (spec.mode != CameraMode::kCanopies && f.norm() > 0 && std::abs(f.normalized().z()) > 0.999) pose.up = Vec3::UnitY();
  return pose;
}

double capsuleViewFraction(const Snapshot& snapshot, const CameraPose& pose, double capsule_radius_m) {
  const Vec3 rel = snapshot.capsule_position_m - pose.eye_m;
  const Vec3 f = (pose.target_m - pose.eye_m).normalized();
  const double depth = rel.dot(f);
  if (!(depth > capsule_radius_m)) return depth > 0 ? 1.0 : 0.0;
  return capsule_radius_m / (depth * std::tan(0.5 * pose.fov_y_rad));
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
