#include "sim/surface_map.h"

#include "physics/capsule_contact_shape.h"

namespace chutesim {
namespace {

const CapsuleContactShape* capsuleSurface(const Model& model) {
  return dynamic_cast<const CapsuleContactShape*>(model.capsule_contact.get());
}

}  // namespace

SurfaceMap surfaceMap(const Model& model) {
  SurfaceMap map;
  const CapsuleContactShape* shape = capsuleSurface(model);
  if (!shape) return map;
  map.meridian_max_m = shape->meridianLength();
  for (const CapsuleContactShape::Band& b : shape->bands()) map.bands.push_back({b.zone, b.from_m, b.to_m});
  for (const CapsuleContactShape::Feature& f : shape->features()) {
    map.features.push_back({f.zone, {f.centre.azimuth_deg, f.centre.meridian_m}, f.half_width_deg, f.half_height_m});
  }
  return map;
}

SurfacePoint unwrapSurfacePoint(const Model& model, const Vec3& point_m) {
  const CapsuleContactShape* shape = capsuleSurface(model);
  if (!shape) return {};
  const CapsuleContactShape::SurfaceCoord c = shape->unwrap(point_m);
  return {c.azimuth_deg, c.meridian_m};
}

}  // namespace chutesim
