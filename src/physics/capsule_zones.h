#pragma once
// The named zones of the capsule's surface (issue 7: riser contact): which part of the vehicle a
// point on or near the shell belongs to (forward bay cover, parachute attach fittings, pitch and yaw
// RCS pods, tunnel and hatch, backshell, heat shield), by the nearest triangle of the mesh asset's
// zones. Body (structural) frame, metres. A contact model asks it where each touch landed.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/vec.h"

namespace chutesim {

struct ZoneTriangles {
  std::string name;
  std::vector<std::array<Vec3, 3>> triangles;
};

// A zone from an indexed mesh group (a mesh asset's zone: its vertices and vertex-index triangles).
ZoneTriangles zoneTriangles(const std::string& name, const std::vector<Vec3>& vertices,
                            const std::vector<std::array<int, 3>>& triangles);

// The point of triangle (a, b, c) nearest to p.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class CapsuleZones {
 public:
  // Zones without triangles are kept (by name) but never hit.
  explicit CapsuleZones(std::vector<ZoneTriangles> zones);

  struct Hit {
    int zone = -1;                                             // index, -1 if there is no triangle at all
    double distance_m = std::numeric_limits<double>::infinity();
    Vec3 closest_m = Vec3::Zero();                             // the nearest point of the surface
  };
  // The zone whose surface is nearest to p. Exact (every triangle that can be nearer is examined;
  // zones are skipped by their bounding spheres).
  Hit nearest(const Vec3& p) const;

  int size() const { return static_cast<int>(m_zones.size()); }
  const std::string& name(int zone) const { return m_zones.at(static_cast<size_t>(zone)).name; }
  int find(const std::string& name) const;  // -1 if absent

 private:
  struct Zone {
    std::string name;
    std::vector<std::array<Vec3, 3>> triangles;
    Vec3 centre = Vec3::Zero();  // bounding sphere of its vertices
    double radius = 0;
  };
  std::vector<Zone> m_zones;
};

}  // namespace chutesim
