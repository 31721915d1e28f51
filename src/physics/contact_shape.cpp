#include "physics/contact_shape.h"

#include <algorithm>
#include <cmath>

namespace chutesim {

CylinderShape::CylinderShape(const Vec3& centre, const Vec3& axis, double radius_m, double half_length_m)
    : m_centre(centre), m_axis(axis.normalized()), m_radius(radius_m), m_half_length(half_length_m) {}

double CylinderShape::boundRadius() const { return std::hypot(m_radius, m_half_length); }

// In the cylinder's (axial a, radial s) half plane the solid is the rectangle |a| <= H, s <= R:
// inside, the nearer of the side and the end; outside, the distance to the rectangle.
ContactQuery CylinderShape::query(const Vec3& p) const {
  const Vec3 d = p - m_centre;
  const double a = d.dot(m_axis);
  const Vec3 radial = d - a * m_axis;
  const double s = radial.norm();
  const Vec3 e_r = s > 1e-12 ? Vec3(radial / s) : Vec3(m_axis.unitOrthogonal());
  const Vec3 e_a = a >= 0 ? m_axis : Vec3(-m_axis);
  const double side = s - m_radius;             // > 0 outside the side
  const double end = std::abs(a) - m_half_length;  // > 0 beyond the end
  ContactQuery q;
  q.zone = 0;
  if (side <= 0 && end <= 0) {
    if (side >= end) {
      q.distance_m = side;
      q.normal = e_r;
      q.point_m = m_centre + a * m_axis + m_radius * e_r;
    } else {
      q.distance_m = end;
      q.normal = e_a;
      q.point_m = m_centre + (a >= 0 ? m_half_length : -m_half_length) * m_axis + s * e_r;
    }
    return q;
  }
  const double ds = std::max(side, 0.0), de = std::max(end, 0.0);
  q.distance_m = std::hypot(ds, de);
  q.normal = ((ds * e_r + de * e_a) / q.distance_m).normalized();
  q.point_m = m_centre + std::clamp(a, -m_half_length, m_half_length) * m_axis + std::min(s, m_radius) * e_r;
  return q;
}

}  // namespace chutesim
