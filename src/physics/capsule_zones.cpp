#include "physics/capsule_zones.h"

#include <algorithm>
#include <cmath>

namespace chutesim {

// The nearest point of a triangle, by which of its seven Voronoi regions (three vertices, three
// edges, the face) holds p, from the signs of dot products with the edge vectors (the classic
// region test, e.g. Ericson, Real-Time Collision Detection, section 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a;  // a degenerate (zero-area) triangle: its first vertex
  return a + ab * (vb / denom) + ac * (vc / denom);
}

ZoneTriangles zoneTriangles(const std::string& name, const std::vector<Vec3>& vertices,
                            const std::vector<std::array<int, 3>>& triangles) {
  ZoneTriangles z;
  z.name = name;
  z.triangles.reserve(triangles.size());
  for (const auto& t : triangles) {
    z.triangles.push_back({vertices.at(static_cast<size_t>(t[0])), vertices.at(static_cast<size_t>(t[1])),
                           vertices.at(static_cast<size_t>(t[2]))});
  }
  return z;
}

CapsuleZones::CapsuleZones(std::vector<ZoneTriangles> zones) {
  for (ZoneTriangles& z : zones) {
    Zone out;
    out.name = std::move(z.name);
    out.triangles = std::move(z.triangles);
    if (!out.triangles.empty()) {
      Vec3 lo = out.triangles.front()[0], hi = lo;
      for (const auto& t : out.triangles) {
        for (const Vec3& v : t) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
        }
      }
      out.centre = 0.5 * (lo + hi);
      for (const auto& t : out.triangles) {
        for (const Vec3& v : t) out.radius = std::max(out.radius, (v - out.centre).norm());
      }
    }
    m_zones.push_back(std::move(out));
  }
}

CapsuleZones::Hit CapsuleZones::nearest(const Vec3& p) const {
  Hit best;
  for (size_t z = 0; z < m_zones.size(); ++z) {
    const Zone& zone = m_zones[z];
    if (zone.triangles.empty()) continue;
    // No point of this zone is nearer than its bounding sphere's surface.
    if ((p - zone.centre).norm() - zone.radius >= best.distance_m) continue;
    for (const auto& t : zone.triangles) {
      const Vec3 q = closestPointOnTriangle(p, t[0], t[1], t[2]);
      const double d = (p - q).norm();
      if (d < best.distance_m) {
        best.distance_m = d;
        best.zone = static_cast<int>(z);
        best.closest_m = q;
      }
    }
  }
  return best;
}

int CapsuleZones::find(const std::string& name) const {
  for (size_t z = 0; z < m_zones.size(); ++z) {
    if (m_zones[z].name == name) return static_cast<int>(z);
  }
  return -1;
}

}  // namespace chutesim
