#include "render/canopy_pose.h"

#include <algorithm>
#include <cmath>

namespace chutesim::render {
namespace {

constexpr double kPackedDiameter_m = 0.05;  // below this projected diameter the canopy is still bagged
constexpr double kOpenHeightRatio = 0.75;   // mouth-to-apex height over radius when fully open
constexpr double kReefedStretch = 0.6;      // extra relative height at zero diameter ratio

}  // namespace

double suspensionLineLength(double full_diameter_m) { return 0.85 * full_diameter_m; }

const RiserSnapshot* activeRiserOf(const Snapshot& snapshot, const std::string& label) {
  for (const auto& r : snapshot.risers) {
    if (r.active && r.label == label) return &r;
  }
  return nullptr;
}

Vec3 CanopyPose::boundCentre() const {
  if (packed) return confluence_m;
  return 0.5 * (confluence_m + skirt_centre_m + axis * height_m);
}

double CanopyPose::boundRadius() const {
  if (packed) return bag_size_m;
  const Vec3 apex = skirt_centre_m + axis * height_m;
  const double half_length = 0.5 * (apex - confluence_m).norm();
  return std::sqrt(half_length * half_length + radius_m * radius_m);
}

CanopyPose canopyPose(const CanopySnapshot& canopy, const Snapshot& snapshot) {
  CanopyPose pose;
  if (!canopy.present) return pose;
  pose.visible = true;

  const RiserSnapshot* riser = canopy.released ? nullptr : activeRiserOf(snapshot, canopy.label);
  Vec3 axis = Vec3::UnitZ();
  if (riser && (riser->end_b_m - riser->end_a_m).norm() > 1e-6) {
    axis = (riser->end_b_m - riser->end_a_m).normalized();
  } else if (canopy.air_velocity_mps.norm() > 0.1) {
    axis = -canopy.air_velocity_mps.normalized();
  }
  pose.axis = axis;
  pose.confluence_m = riser ? riser->end_b_m : canopy.position_m;

  const double diameter = std::max(0.0, canopy.diameter_m);
  if (diameter < kPackedDiameter_m) {
    pose.packed = true;
    pose.confluence_m = canopy.position_m;
    pose.skirt_centre_m = canopy.position_m;
    return pose;
  }
  const double full = std::max(canopy.full_diameter_m, diameter);
  const double ratio = std::clamp(diameter / full, 0.0, 1.0);
  pose.radius_m = 0.5 * diameter;
  pose.height_m = 0.5 * full * kOpenHeightRatio * (1.0 + kReefedStretch * (1.0 - ratio));
  pose.skirt_centre_m = pose.confluence_m + axis * suspensionLineLength(full);
  return pose;
}

}  // namespace chutesim::render
