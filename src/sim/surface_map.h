#pragma once
// The capsule's contact surface unwrapped (the contact map of a stress sweep, issue 7): azimuth
// about the symmetry axis (deg, atan2(z, y) in the structural frame) against the meridian distance
// from the heat-shield nose (m), the zones as bands of meridian distance and the boxes on the shell
// (pods, fittings) as features. Empty for a model without a contact surface.
#include <string>
#include <vector>

#include "core/vec.h"
#include "sim/model.h"

namespace chutesim {

struct SurfacePoint {
  double azimuth_deg = 0;
  double meridian_m = 0;
};

struct SurfaceMap {
  double meridian_max_m = 0;
  struct Band {
    std::string zone;
    double from_m = 0, to_m = 0;
  };
  struct Feature {
    std::string zone;
    SurfacePoint centre;
    double half_width_deg = 0, half_height_m = 0;
  };
  std::vector<Band> bands;
  std::vector<Feature> features;
};

SurfaceMap surfaceMap(const Model& model);
// Where a point on (or near) the surface lands on the map; structural frame.
SurfacePoint unwrapSurfacePoint(const Model& model, const Vec3& point_m);

}  // namespace chutesim
