#pragma once
// A solid that riser lines collide with (issue 7: riser contact), in its own frame: for the capsule,
// the structural frame of its mesh asset (metres, x from the heat-shield nose toward the apex). The
// physics world places it on a body by an offset (the shape frame's origin in body axes).
//
// A query gives the signed distance of a point to the solid's surface (negative inside), the
// outward normal and the nearest surface point there, and which named zone of the surface that is.
// A line's contact solve needs the distance and normal to be exact on and near the surface and
// inside it (a node that has gone in must come out through the nearest face); far outside, a lower
// bound is enough, because a contact is only made within a few centimetres.
#include <memory>
#include <string>
#include <vector>

#include "core/vec.h"

namespace chutesim {

struct ContactQuery {
  double distance_m = 1e300;    // signed: < 0 inside the solid
  Vec3 normal = Vec3::UnitX();  // outward unit normal of the surface nearest the point
  Vec3 point_m = Vec3::Zero();  // that nearest surface point (shape frame)
  int zone = -1;                // index into zoneNames(), -1 if none
};

class ContactShape {
 public:
  virtual ~ContactShape() = default;
  // Every point of the solid lies within this sphere (shape frame): the broad phase.
  virtual Vec3 boundCentre() const = 0;
  virtual double boundRadius() const = 0;
  virtual ContactQuery query(const Vec3& p) const = 0;
  // The zone names the queries index (the capsule's: forward_bay_cover, attach_fittings, ...).
  virtual const std::vector<std::string>& zoneNames() const = 0;
};

// A straight circular cylinder of radius r about the line through `centre` along unit `axis`,
// `half_length` each side of the centre, with flat ends: the fixed drum of the capstan test.
class CylinderShape final : public ContactShape {
 public:
  CylinderShape(const Vec3& centre, const Vec3& axis, double radius_m, double half_length_m);
  Vec3 boundCentre() const override { return m_centre; }
  double boundRadius() const override;
  ContactQuery query(const Vec3& p) const override;
  const std::vector<std::string>& zoneNames() const override { return m_zones; }

 private:
  Vec3 m_centre, m_axis;
  double m_radius, m_half_length;
  std::vector<std::string> m_zones{"cylinder"};
};

}  // namespace chutesim
