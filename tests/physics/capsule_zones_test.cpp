// Capsule zones (issue 7): the nearest point of a triangle against a brute-force search, and the
// zone of points just outside the shipped capsule mesh's parts.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "physics/capsule_zones.h"
#include "scene/mesh_asset.h"

using namespace chutesim;

namespace {

// The nearest of (N+1)(N+2)/2 points spread over the triangle by barycentric coordinates.
double sampledDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
    }
  }
  return best;
}

CapsuleZones shippedCapsule() {
  const MeshAsset mesh = loadMesh(std::string(CHUTESIM_SOURCE_DIR) + "/assets/mesh/capsule.obj", SourceLoc{});
  std::vector<ZoneTriangles> zones;
  for (const MeshZone& z : mesh.zones) zones.push_back(zoneTriangles(z.name, z.vertices, z.triangles));
  return CapsuleZones(std::move(zones));
}

// The centroid of the vertices the zone's triangles use.
Vec3 centroid(const MeshZone& z) {
  Vec3 c = Vec3::Zero();
  for (const auto& t : z.triangles) {
    for (int i : t) c += z.vertices[static_cast<size_t>(i)];
  }
  return c / static_cast<double>(3 * z.triangles.size());
}

}  // namespace

TEST_CASE("capsule zones: the nearest point of a triangle agrees with a brute-force search") {
  std::mt19937_64 rng(7);  // test inputs only; the simulation never uses std:: distributions
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  constexpr int kGrid = 150;
  for (int k = 0; k < 300; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const Vec3 q = closestPointOnTriangle(p, a, b, c);
    const double exact = (p - q).norm();
    const double sampled = sampledDistance(p, a, b, c, kGrid);
    // The sampled minimum cannot be nearer than the exact one, and is within a grid cell of it.
    const double cell = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / kGrid;
    CHECK(exact <= sampled + 1e-12);
    CHECK(sampled - exact <= cell);
    // q is in the triangle's plane and inside it (barycentric coordinates >= 0).
    const Vec3 n = (b - a).cross(c - a);
    CHECK(std::abs(n.normalized().dot(q - a)) < 1e-9);
    const double area = n.norm();
    const double wa = (b - q).cross(c - q).dot(n) / (area * area), wb = (c - q).cross(a - q).dot(n) / (area * area);
    CHECK(wa >= -1e-9);
    CHECK(wb >= -1e-9);
    CHECK(1 - wa - wb >= -1e-9);
  }
  // A degenerate triangle does not divide by zero (the strict test main traps it).
  CHECK((closestPointOnTriangle(Vec3(1, 1, 1), Vec3::Zero(), Vec3::Zero(), Vec3::Zero())).norm() == 0.0);
}

TEST_CASE("capsule zones: points just outside each part of the shipped capsule land in that part") {
  const CapsuleZones zones = shippedCapsule();
  const MeshAsset mesh = loadMesh(std::string(CHUTESIM_SOURCE_DIR) + "/assets/mesh/capsule.obj", SourceLoc{});
  REQUIRE(zones.size() == 8);
  const auto zoneAt = [&](const Vec3& p) { return zones.name(zones.nearest(p).zone); };
  // Along the axis: below the heat shield's centre, and above the hatch.
  CHECK(zoneAt(Vec3(-0.3, 0, 0)) == "heat_shield");
  CHECK(zones.nearest(Vec3(-0.3, 0, 0)).distance_m == doctest::Approx(0.3).epsilon(0.02));
  CHECK(zoneAt(Vec3(3.6, 0, 0)) == "tunnel_hatch");
  // The forward bay cover: the ring between the tunnel and the cone's edge, just above it.
  CHECK(zoneAt(Vec3(3.03, 0.0, 0.8)) == "forward_bay_cover");
  // The backshell's cone half way up, on the side away from the apex marker.
  const Vec3 marker = centroid(*std::find_if(mesh.zones.begin(), mesh.zones.end(), [](const MeshZone& z) {
    return z.name == "apex_side_marker";
  }));
  const Vec3 away = -Vec3(0, marker.y(), marker.z()).normalized();
  CHECK(zoneAt(Vec3(1.5, 0, 0) + 3.0 * away) == "backshell");
  // The parts that stand proud of the shell (a zone may hold several, e.g. two pods): 3 cm radially
  // outside the part's vertex farthest from the capsule's axis.
  for (const char* part : {"rcs_pitch", "rcs_yaw", "attach_fittings"}) {
    CAPTURE(part);
    const MeshZone& z = *std::find_if(mesh.zones.begin(), mesh.zones.end(), [&](const MeshZone& m) { return m.name == part; });
    Vec3 far = Vec3::Zero();
    for (const auto& t : z.triangles) {
      for (int i : t) {
        const Vec3& v = z.vertices[static_cast<size_t>(i)];
        if (std::hypot(v.y(), v.z()) > std::hypot(far.y(), far.z())) far = v;
      }
    }
    CHECK(zoneAt(far + 0.03 * Vec3(0, far.y(), far.z()).normalized()) == part);
    CHECK(zones.nearest(far + 0.03 * Vec3(0, far.y(), far.z()).normalized()).distance_m == doctest::Approx(0.03).epsilon(1e-6));
  }
  CHECK(zones.find("heat_shield") >= 0);
  CHECK(zones.find("no such zone") == -1);
}
