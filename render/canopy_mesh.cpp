#include "render/canopy_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/vec.h"

namespace chutesim::render {
namespace {

constexpr double kVentAngle = 0.10;    // rad from the apex: the vent hole
constexpr double kSkirtAngle = 1.75;   // rad from the apex: past 90 deg, so the skirt turns in a little
constexpr double kGoreBulge = 0.045;   // relative radius gained mid-gore

// Meridian profile: radius and height (before normalisation) at angle phi from the apex.
double profileHeight(double phi) { return std::cos(phi) - std::cos(kSkirtAngle); }
const double kHeightScale = 1.0 / profileHeight(kVentAngle);  // vent at z = 1

Vec3 domePoint(int gores, double gore_pos, double ring_t) {
  const double phi = kVentAngle + ring_t * (kSkirtAngle - kVentAngle);
  const double around = 2.0 * kPi * gore_pos / gores;
  const double frac = gore_pos - std::floor(gore_pos);
  // Bulge between seams, none at the vent, most toward the skirt.
  const double r = std::sin(phi) * (1.0 + kGoreBulge * std::sin(kPi * frac) * std::sin(0.5 * kPi * ring_t + 0.3));
  return {r * std::cos(around), r * std::sin(around), profileHeight(phi) * kHeightScale};
}

}  // namespace

void domeSkirtPoint(int gores, int k, float& x, float& y) {
  const Vec3 p = domePoint(gores, static_cast<double>(k), 1.0);
  x = static_cast<float>(p.x());
  y = static_cast<float>(p.y());
}

std::vector<LitVertex> buildCanopyDome(int gores, int rings, int strips_per_gore) {
  std::vector<LitVertex> out;
  const double du = 1.0 / strips_per_gore, dt = 1.0 / rings, h = 1e-4;
  for (int g = 0; g < gores; ++g) {
    const float parity = static_cast<float>(g % 2);
    // Normals from the surface's partial derivatives, within the gore (a crease shows at seams).
    auto vertex = [&](double u, double t) {
      const double gu = g + std::clamp(u, h, 1.0 - h);
      const Vec3 p = domePoint(gores, g + u, t);
      const Vec3 pu = domePoint(gores, gu + h, t) - domePoint(gores, gu - h, t);
      const Vec3 pt = domePoint(gores, gu, std::min(t + h, 1.0)) - domePoint(gores, gu, std::max(t - h, 0.0));
      Vec3 n = pt.cross(pu);  // outward: toward the skirt x around the axis
      n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
      return LitVertex{{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                       {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                       {parity, 0.0f, 0.0f},
                       0.0f};
    };
    for (int s = 0; s < strips_per_gore; ++s) {
      for (int r = 0; r < rings; ++r) {
        const double u0 = s * du, u1 = (s + 1) * du, t0 = r * dt, t1 = (r + 1) * dt;
        const LitVertex a = vertex(u0, t0), b = vertex(u1, t0), c = vertex(u1, t1), d = vertex(u0, t1);
        out.insert(out.end(), {a, b, c, a, c, d});
      }
    }
  }
  return out;
}

std::vector<LitVertex> buildUnitBox() {
  std::vector<LitVertex> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      const Vec3 u = Vec3::Unit((axis + 1) % 3) * 0.5, v = Vec3::Unit((axis + 2) % 3) * 0.5;
      const Vec3 c = 0.5 * n;
      Vec3 corners[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
      if (sign < 0) std::swap(corners[1], corners[3]);  // keep counter-clockwise seen from outside
      auto vert = [&](const Vec3& p) {
        return LitVertex{{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                         {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                         {1.0f, 1.0f, 1.0f},
                         0.0f};
      };
      out.insert(out.end(), {vert(corners[0]), vert(corners[1]), vert(corners[2]), vert(corners[0]),
                             vert(corners[2]), vert(corners[3])});
    }
  }
  return out;
}

}  // namespace chutesim::render
