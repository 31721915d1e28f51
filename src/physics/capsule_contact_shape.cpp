#include "physics/capsule_contact_shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace chutesim {

namespace {

// Tolerances of the construction, m unless stated. The mesh's vertices are written to 1e-6 m.
// A profile point this near the line through its neighbours is on it (well above the vertices'
// rounding, well below the sagitta between the heat shield's rings, about 2e-4 m).
constexpr double kCollinear_m = 1e-5;
// Every vertex of a revolved group lies this near its profile's hull (the vertices scatter by the
// rounding, the hull drops points kCollinear_m from its edges; a dropped ring of the heat shield
// would be 2e-4 m in).
constexpr double kOnHull_m = 1e-4;
// Stations along a profile edge nearer than this are one (the rounding scatters a ring's vertices).
constexpr double kMinEdge_m = 1e-4;
// A profile edge is surface where its midpoint, on a meridian of mesh vertices, is this near a
// mesh triangle; anywhere else (the axis, the faces where two pieces meet) it is some 5 cm or more
// away (the cone's top, under the bay cover's 6 cm ring, is the nearest).
constexpr double kOnMesh_m = 1e-4;
// Two box triangles are on one plane when their normals' dot product is within this of 1 (the
// rounding tilts a 0.1 m face by some 1e-5 rad) and each vertex of the one lies within
// kSameOffsetPerSize times its own triangle's size of the other's plane. Relative, not absolute
// (issue 18): an absolute offset, measured from the origin, grew with the box's distance from it
// and split a face of a box written to 6 decimals 3 m out into two planes.
constexpr double kSamePlane = 1e-6;
constexpr double kSameOffsetPerSize = 1e-3;
// A group goes around the body axis when no gap between its vertices' azimuths exceeds this, and
// the centroid of its vertices is within kOnAxisPerRadius of its largest radius from the axis.
constexpr double kMaxAzimuthGap_rad = 30.0 * kDegToRad;
constexpr double kOnAxisPerRadius = 0.02;
// A box's face normals are orthogonal to within this (cosine).
constexpr double kOrthogonal = 1e-3;
// Nearer than this to the axis, a point's radial direction is taken as +y; nearer than this to
// its nearest surface point, the normal is that edge's.
constexpr double kTiny_m = 1e-9;

using Vec2 = Eigen::Vector2d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string quoted(const std::string& name) { return "'" + name + "'"; }

Vec2 halfPlane(const Vec3& v) { return Vec2(v.x(), std::sqrt(v.y() * v.y() + v.z() * v.z())); }

// Whether a group is a surface of revolution about +x, by the rule of issue 18 that needs no name:
// its vertices go all the way around the axis (no azimuth gap over kMaxAzimuthGap_rad) about a
// centre on it.
bool aroundTheAxis(const ZoneTriangles& g) {
  std::vector<double> azimuths;
  Vec3 sum = Vec3::Zero();
  double widest = 0;
  size_t count = 0;
  for (const auto& t : g.triangles) {
    for (const Vec3& v : t) {
      sum += v;
      ++count;
      widest = std::max(widest, halfPlane(v).y());
    }
  }
  if (!(widest > 0)) return false;
  for (const auto& t : g.triangles) {
    for (const Vec3& v : t) {
      if (halfPlane(v).y() > 1e-6 * widest) azimuths.push_back(std::atan2(v.z(), v.y()));
    }
  }
  const Vec3 centroid = sum / static_cast<double>(count);
  if (std::hypot(centroid.y(), centroid.z()) > kOnAxisPerRadius * widest || azimuths.size() < 3) return false;
  std::sort(azimuths.begin(), azimuths.end());
  double gap = azimuths.front() + 2 * kPi - azimuths.back();
  for (size_t i = 1; i < azimuths.size(); ++i) gap = std::max(gap, azimuths[i] - azimuths[i - 1]);
  return gap <= kMaxAzimuthGap_rad;
}

// The groups' vertices in the (x, rho) half plane.
std::vector<Vec2> profilePoints(const std::vector<const ZoneTriangles*>& groups) {
  std::vector<Vec2> points;
  for (const ZoneTriangles* g : groups) {
    for (const auto& t : g->triangles) {
      for (const Vec3& v : t) points.push_back(halfPlane(v));
    }
  }
  return points;
}

std::string groupNames(const std::vector<const ZoneTriangles*>& groups) {
  std::string out = groups.size() == 1 ? "mesh group " : "mesh groups ";
  for (size_t i = 0; i < groups.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == groups.size() ? " and " : ", ") + quoted(groups[i]->name);
  }
  return out;
}

// The convex hull of `points` (Andrew's monotone chain), clockwise in the (x, rho) plane (up the
// nose first, with x to the right and rho up) from its lowest-x, lowest-rho point. Points within
// kCollinear_m of the line through their neighbours are dropped.
std::vector<Vec2> convexHullClockwise(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  // Whether b turns left of o -> a by more than the tolerance.
  const auto leftTurn = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return cross2(a - o, b - o) > kCollinear_m * (b - o).norm();
  };
  std::vector<Vec2> hull;
  const auto chain = [&](auto begin, auto end, size_t floor) {
    for (auto it = begin; it != end; ++it) {
      while (hull.size() >= floor + 2 && !leftTurn(hull[hull.size() - 2], hull.back(), *it)) hull.pop_back();
      hull.push_back(*it);
    }
  };
  chain(points.begin(), points.end(), 0);  // lower chain, left to right
  const size_t lower = hull.size() - 1;
  chain(points.rbegin() + 1, points.rend(), lower);  // upper chain, right to left
  hull.pop_back();                                   // the first point again
  // Counter-clockwise from the first point; reverse all but it.
  std::reverse(hull.begin() + 1, hull.end());
  return hull;
}

// The profile of `points` closed along the axis (from their lowest to their highest x): the points
// with the axis's two, their clockwise hull, and how deep the deepest point lies inside it (0 for a
// convex profile).
struct Profile {
  std::vector<Vec2> points;
  std::vector<Vec2> polygon;
  double hollow_m = 0;
};
Profile closedProfile(std::vector<Vec2> points) {
  const auto [x_lo, x_hi] = std::minmax_element(points.begin(), points.end(),
                                                [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  const Vec2 axis_lo(x_lo->x(), 0), axis_hi(x_hi->x(), 0);
  points.push_back(axis_lo);
  points.push_back(axis_hi);
  Profile p;
  p.polygon = convexHullClockwise(points);
  for (const Vec2& v : points) {
    double outside = -1e300;
    for (size_t i = 0; i < p.polygon.size(); ++i) {
      const Vec2 a = p.polygon[i], b = p.polygon[(i + 1) % p.polygon.size()];
      const double length = (b - a).norm();
      if (!(length > 0)) continue;
      const Vec2 u = (b - a) / length;
      outside = std::max(outside, Vec2(-u.y(), u.x()).dot(v - a));
    }
    p.hollow_m = std::max(p.hollow_m, -outside);
  }
  p.points = std::move(points);
  return p;
}

// The distance from p to the nearest of the group's triangles.
double distanceTo(const ZoneTriangles& g, const Vec3& p) {
  double best = 1e300;
  for (const auto& t : g.triangles) best = std::min(best, (p - closestPointOnTriangle(p, t[0], t[1], t[2])).norm());
  return best;
}

}  // namespace

CapsuleContactShape::CapsuleContactShape(const std::vector<ZoneTriangles>& groups) {
  // The mesh's groups are its zones, named as the mesh names them (issue 18); their geometry says
  // what each is, by rules that need no name:
  //  - a group that goes around the body axis is a surface of revolution, a zone of the profile;
  //    in order of their lowest x, such groups are joined into one convex piece for as long as the
  //    joined profile stays convex, and start a new piece where it would not (the shipped mesh:
  //    heat shield with backshell, then the forward bay cover, then the tunnel);
  //  - any other group whose every vertex lies on a piece's profile is a patch of that shell (a
  //    painted stripe): it shapes the profile and belongs to the zone of the nearest revolved
  //    group;
  //  - the rest are solids off the axis, made of closed boxes (fittings, pods), each group a zone.
  // Zones: the revolved ones nose to lid, then the boxes' groups, in the mesh's order. A group
  // without triangles is left out.
  std::vector<const ZoneTriangles*> revolved, others;
  for (const ZoneTriangles& g : groups) {
    if (g.triangles.empty()) continue;
    (aroundTheAxis(g) ? revolved : others).push_back(&g);
  }
  if (revolved.empty()) {
    throw std::invalid_argument("capsule contact shape: no mesh group goes around the body axis (+x), so there is no "
                                "shell to touch (a heat shield, a backshell)");
  }
  for (const ZoneTriangles* g : revolved) {
    const Profile own = closedProfile(profilePoints({g}));
    if (own.hollow_m > kOnHull_m) {
      throw std::invalid_argument("capsule contact shape: the profile of " + groupNames({g}) + " is not convex (a vertex lies " +
                                  std::to_string(own.hollow_m) + " m inside its hull)");
    }
  }
  const auto lowestX = [](const ZoneTriangles* g) {
    double lo = 1e300;
    for (const auto& t : g->triangles) {
      for (const Vec3& v : t) lo = std::min(lo, v.x());
    }
    return lo;
  };
  std::stable_sort(revolved.begin(), revolved.end(),
                   [&](const ZoneTriangles* a, const ZoneTriangles* b) { return lowestX(a) < lowestX(b); });
  std::vector<std::vector<const ZoneTriangles*>> pieces;
  for (const ZoneTriangles* g : revolved) {
    if (!pieces.empty()) {
      std::vector<const ZoneTriangles*> joined = pieces.back();
      joined.push_back(g);
      if (closedProfile(profilePoints(joined)).hollow_m <= kOnHull_m) {
        pieces.back() = joined;
        continue;
      }
    }
    pieces.push_back({g});
  }
  for (const auto& piece : pieces) {
    for (const ZoneTriangles* g : piece) m_zone_names.push_back(g->name);
  }
  // Patches: on a piece's profile, within kOnHull_m.
  std::map<std::string, int> zone_of;  // mesh group -> zone, for the profile's edges
  for (size_t z = 0; z < m_zone_names.size(); ++z) zone_of[m_zone_names[z]] = static_cast<int>(z);
  std::vector<const ZoneTriangles*> solids;
  std::vector<Profile> piece_profiles;  // of the revolved groups alone
  for (const auto& piece : pieces) piece_profiles.push_back(closedProfile(profilePoints(piece)));
  for (const ZoneTriangles* g : others) {
    const std::vector<Vec2> points = profilePoints({g});
    int on_piece = -1;
    for (size_t k = 0; k < pieces.size() && on_piece < 0; ++k) {
      const Profile& hull = piece_profiles[k];
      bool on = true;
      for (const Vec2& v : points) {
        double d = 1e300;
        for (size_t i = 0; i < hull.polygon.size(); ++i) {
          const Vec2 a = hull.polygon[i], b = hull.polygon[(i + 1) % hull.polygon.size()];
          const Vec2 ab = b - a;
          const double t = ab.squaredNorm() > 0 ? std::clamp((v - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
          d = std::min(d, (v - (a + t * ab)).norm());
        }
        on = on && d <= kOnHull_m;
      }
      if (on) on_piece = static_cast<int>(k);
    }
    if (on_piece < 0) {
      solids.push_back(g);
      continue;
    }
    // The zone of the piece's revolved group nearest to the patch's first vertex.
    const Vec3 v = g->triangles.front()[0];
    int best = zone_of[pieces[static_cast<size_t>(on_piece)].front()->name];
    double best_d = 1e300;
    for (const ZoneTriangles* r : pieces[static_cast<size_t>(on_piece)]) {
      const double d = distanceTo(*r, v);
      if (d < best_d) {
        best_d = d;
        best = zone_of[r->name];
      }
    }
    zone_of[g->name] = best;
    pieces[static_cast<size_t>(on_piece)].push_back(g);
  }

  // The revolved groups' and patches' triangles alone classify the profile's edges (the boxes
  // would shadow the shell).
  std::vector<ZoneTriangles> hull_groups;
  for (const auto& piece : pieces) {
    for (const ZoneTriangles* g : piece) hull_groups.push_back(*g);
  }
  const CapsuleZones hull(std::move(hull_groups));
  std::vector<int> hull_zone;  // the zone of each of hull's groups
  for (int i = 0; i < hull.size(); ++i) hull_zone.push_back(zone_of[hull.name(i)]);

  // Sample the edges on the meridian of the widest vertex: the mesh's rings share their azimuths,
  // so on it the mesh's facets pass through the profile (elsewhere they cut inside it).
  Vec3 widest = Vec3::Zero();
  for (const auto& piece : pieces) {
    for (const ZoneTriangles* g : piece) {
      for (const auto& t : g->triangles) {
        for (const Vec3& v : t) {
          if (halfPlane(v).y() > halfPlane(widest).y()) widest = v;
        }
      }
    }
  }
  const double azimuth = std::atan2(widest.z(), widest.y());

  std::vector<Vec2> outline;
  for (const auto& piece : pieces) {
    const std::vector<Vec2> more = addRevolvedPiece(piece, groupNames(piece), hull, hull_zone, azimuth);
    outline.insert(outline.end(), more.begin(), more.end());
  }
  for (Edge& e : m_edges) {
    e.meridian0 = m_meridian_length;
    m_meridian_length += e.length;
  }

  for (const ZoneTriangles* g : solids) {
    m_zone_names.push_back(g->name);
    addBoxes(*g, static_cast<int>(m_zone_names.size()) - 1);
  }

  // The bounding sphere: about the middle of the pieces' extent, out to the farthest point of
  // each profile vertex's circle and each box corner.
  Vec3 lo(1e300, 1e300, 1e300), hi = -lo;
  for (const Vec2& v : outline) {
    lo = lo.cwiseMin(Vec3(v.x(), -v.y(), -v.y()));
    hi = hi.cwiseMax(Vec3(v.x(), v.y(), v.y()));
  }
  for (const Box& b : m_boxes) {
    lo = lo.cwiseMin(b.centre - Vec3::Constant(b.radius));
    hi = hi.cwiseMax(b.centre + Vec3::Constant(b.radius));
  }
  m_bound_centre = 0.5 * (lo + hi);
  const double off_axis = std::hypot(m_bound_centre.y(), m_bound_centre.z());
  for (const Vec2& v : outline) {
    m_bound_radius = std::max(m_bound_radius, std::hypot(v.x() - m_bound_centre.x(), v.y() + off_axis));
  }
  for (const Box& b : m_boxes) m_bound_radius = std::max(m_bound_radius, (b.centre - m_bound_centre).norm() + b.radius);
}

// The profile is the convex hull of the groups' vertices in the (x, rho) plane, closed along the
// axis (from the lowest to the highest x of the vertices). Each hull edge is cut at the mesh's stations on it (where the forward bay disc meets the
// tunnel, say); each cut is surface if mesh triangles lie on it, with the zone of the nearest
// triangle, and consecutive cuts of one edge alike are joined again.
std::vector<CapsuleContactShape::Vec2> CapsuleContactShape::addRevolvedPiece(
    const std::vector<const ZoneTriangles*>& groups, const std::string& what, const CapsuleZones& hull,
    const std::vector<int>& hull_zone, double azimuth_rad) {
  const Profile profile = closedProfile(profilePoints(groups));
  const std::vector<Vec2>& points = profile.points;
  const std::vector<Vec2>& polygon = profile.polygon;
  double area2 = 0;
  for (size_t i = 0; i < polygon.size(); ++i) area2 += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  if (polygon.size() < 3 || !(-area2 > kCollinear_m)) {  // clockwise: negative area
    throw std::invalid_argument("capsule contact shape: " + what + " span no area about the x axis");
  }

  const Vec3 e_rho(0, std::cos(azimuth_rad), std::sin(azimuth_rad));
  const auto zoneOf = [&](int hull_group) { return hull_zone[static_cast<size_t>(hull_group)]; };

  Piece piece;
  piece.first_edge = m_edges.size();
  Vec2 lo = polygon.front(), hi = lo;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
    const double length = (b - a).norm();
    if (!(length > 0)) continue;  // a repeated vertex bounds nothing
    const Vec2 u = (b - a) / length;
    const Vec2 n(-u.y(), u.x());  // outward, the polygon being clockwise
    piece.lines.push_back({n, n.dot(a)});

    // The stations on this edge (a ring's vertices, scattered by rounding, make one), then the
    // cuts between them.
    std::vector<double> inner;
    for (const Vec2& v : points) {
      const double t = (v - a).dot(u);
      if (std::abs(cross2(u, v - a)) <= kCollinear_m && t > kMinEdge_m && t < length - kMinEdge_m) inner.push_back(t);
    }
    std::sort(inner.begin(), inner.end());
    std::vector<double> stations = {0.0};
    for (double t : inner) {
      if (t - stations.back() >= kMinEdge_m) stations.push_back(t);
    }
    stations.push_back(length);

    double from = 0;
    int run_zone = -1;
    bool run_surface = false;
    const auto closeRun = [&](double to) {
      if (run_surface) m_edges.push_back({a + from * u, u, n, to - from, 0.0, run_zone});
    };
    for (size_t k = 0; k + 1 < stations.size(); ++k) {
      const Vec2 mid = a + 0.5 * (stations[k] + stations[k + 1]) * u;
      const CapsuleZones::Hit h = hull.nearest(Vec3(mid.x(), 0, 0) + mid.y() * e_rho);
      const bool surface = h.distance_m < kOnMesh_m;
      const int zone = zoneOf(h.zone);
      if (k == 0 || surface != run_surface || (surface && zone != run_zone)) {
        if (k > 0) closeRun(stations[k]);
        from = stations[k];
        run_zone = zone;
        run_surface = surface;
      }
    }
    closeRun(length);
  }
  piece.end_edge = m_edges.size();
  // On a convex profile every vertex of the surface lies on the hull; one inside it means the
  // hull would fill in a hollow of the mesh (a patch that does not lie on its shell).
  if (profile.hollow_m > kOnHull_m) {
    throw std::invalid_argument("capsule contact shape: the profile of " + what + " is not convex (a vertex lies " +
                                std::to_string(profile.hollow_m) + " m inside its hull)");
  }
  if (piece.end_edge == piece.first_edge) {
    throw std::invalid_argument("capsule contact shape: no profile edge of " + what + " lies on the mesh");
  }
  piece.centre = 0.5 * (lo + hi);
  for (const Vec2& v : polygon) piece.radius = std::max(piece.radius, (v - piece.centre).norm());
  m_pieces.push_back(std::move(piece));
  return polygon;
}

// A box group's triangles fall into closed boxes, the sets of triangles that share vertices. Each
// box's distinct face planes (outward by the counter-clockwise winding) must be three opposite
// pairs at right angles; the box's axes are those pairs' normals, made exactly orthonormal, and
// its extent along each is that of its vertices.
void CapsuleContactShape::addBoxes(const ZoneTriangles& group, int zone) {
  const auto& tris = group.triangles;
  std::vector<size_t> root(tris.size());
  std::iota(root.begin(), root.end(), size_t{0});
  const auto rootOf = [&](size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (size_t i = 0; i < tris.size(); ++i) {
    for (size_t j = i + 1; j < tris.size(); ++j) {
      bool shared = false;
      for (const Vec3& v : tris[i]) {
        for (const Vec3& w : tris[j]) shared = shared || v == w;
      }
      if (shared) root[rootOf(i)] = rootOf(j);
    }
  }
  std::vector<size_t> clusters;
  for (size_t i = 0; i < tris.size(); ++i) {
    if (std::find(clusters.begin(), clusters.end(), rootOf(i)) == clusters.end()) clusters.push_back(rootOf(i));
  }

  for (size_t c = 0; c < clusters.size(); ++c) {
    const std::string where = "capsule contact shape: mesh group " + quoted(group.name) + ": box " + std::to_string(c + 1) +
                              " of " + std::to_string(clusters.size());
    std::vector<std::pair<Vec3, double>> planes;  // outward unit normal, offset (m)
    std::vector<Vec3> corners;
    for (size_t i = 0; i < tris.size(); ++i) {
      if (rootOf(i) != clusters[c]) continue;
      const auto& t = tris[i];
      corners.insert(corners.end(), t.begin(), t.end());
      const Vec3 cross = (t[1] - t[0]).cross(t[2] - t[0]);
      if (!(cross.norm() > 0)) continue;  // a degenerate triangle bounds nothing
      const Vec3 n = cross.normalized();
      const double size = std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
      const bool known = std::any_of(planes.begin(), planes.end(), [&](const auto& p) {
        return p.first.dot(n) > 1 - kSamePlane &&
               std::all_of(t.begin(), t.end(), [&](const Vec3& v) {
                 return std::abs(p.first.dot(v) - p.second) < kSameOffsetPerSize * size;
               });
      });
      if (!known) planes.emplace_back(n, n.dot(t[0]));
    }
    if (planes.size() != 6) {
      throw std::invalid_argument(where + " neither goes around the body axis nor lies on its shell, and is not a closed "
                                  "box (" + std::to_string(planes.size()) + " face planes; off the axis, closed boxes are "
                                  "the solids supported)");
    }
    std::vector<Vec3> axes;
    std::vector<bool> paired(planes.size(), false);
    for (size_t i = 0; i < planes.size(); ++i) {
      if (paired[i]) continue;
      for (size_t j = i + 1; j < planes.size(); ++j) {
        if (!paired[j] && planes[i].first.dot(planes[j].first) < -1 + kSamePlane) {
          paired[i] = paired[j] = true;
          axes.push_back((planes[i].first - planes[j].first).normalized());
          break;
        }
      }
    }
    if (axes.size() != 3 || std::abs(axes[0].dot(axes[1])) > kOrthogonal || std::abs(axes[0].dot(axes[2])) > kOrthogonal ||
        std::abs(axes[1].dot(axes[2])) > kOrthogonal) {
      throw std::invalid_argument(where + " is not a box (its faces are not three opposite pairs at right angles)");
    }
    Box box;
    box.zone = zone;
    const Vec3 a1 = (axes[1] - axes[1].dot(axes[0]) * axes[0]).normalized();
    box.axes.col(0) = axes[0];
    box.axes.col(1) = a1;
    box.axes.col(2) = axes[0].cross(a1);
    Vec3 lo = box.axes.transpose() * corners.front(), hi = lo;
    for (const Vec3& v : corners) {
      lo = lo.cwiseMin(box.axes.transpose() * v);
      hi = hi.cwiseMax(box.axes.transpose() * v);
    }
    box.centre = box.axes * (0.5 * (lo + hi));
    box.half = 0.5 * (hi - lo);
    box.radius = box.half.norm();
    m_boxes.push_back(box);
  }
}

// The nearest surface edge over the pieces, and whether q is inside one of them. A piece whose
// bounding circle is farther than the best edge so far holds neither q nor a nearer edge.
CapsuleContactShape::ProfileHit CapsuleContactShape::nearestOnProfile(const Vec2& q) const {
  ProfileHit hit;
  for (const Piece& piece : m_pieces) {
    const double reach = (q - piece.centre).norm() - piece.radius;
    if (reach > 0 && reach * reach >= hit.dist2) continue;
    if (!hit.inside) {
      hit.inside = std::all_of(piece.lines.begin(), piece.lines.end(),
                               [&](const Line& l) { return l.n.dot(q) <= l.offset; });
    }
    for (size_t i = piece.first_edge; i < piece.end_edge; ++i) {
      const Edge& e = m_edges[i];
      const Vec2 d = q - e.a;
      const double t = std::clamp(d.dot(e.u), 0.0, e.length);
      const double d2 = (d - t * e.u).squaredNorm();
      if (d2 < hit.dist2) {
        hit.dist2 = d2;
        hit.edge = &e;
        hit.t = t;
      }
    }
  }
  return hit;
}

// In the (x, rho) plane the revolved surface is exact: the nearest point of a surface of revolution
// lies in p's meridian plane. The 2D normal is the edge's where the nearest point is inside the edge,
// else the direction between p and the vertex; e_rho maps it back.
ContactQuery CapsuleContactShape::query(const Vec3& p) const {
  const double rho = std::sqrt(p.y() * p.y() + p.z() * p.z());
  const Vec3 e_rho = rho > kTiny_m ? Vec3(0, p.y() / rho, p.z() / rho) : Vec3(Vec3::UnitY());
  const Vec2 q(p.x(), rho);
  const ProfileHit hit = nearestOnProfile(q);
  const Edge& e = *hit.edge;
  const double dist = std::sqrt(hit.dist2);
  const Vec2 nearest = e.a + hit.t * e.u;
  const bool at_vertex = hit.t <= 0 || hit.t >= e.length;
  const Vec2 n = at_vertex && dist > kTiny_m ? Vec2((hit.inside ? nearest - q : q - nearest) / dist) : e.n;

  ContactQuery best;
  best.distance_m = hit.inside ? -dist : dist;
  best.normal = Vec3(n.x(), 0, 0) + n.y() * e_rho;
  best.point_m = Vec3(nearest.x(), 0, 0) + nearest.y() * e_rho;
  best.zone = e.zone;
  for (const Box& box : m_boxes) {
    // No point of the box is nearer than its bounding sphere, nor deeper than its radius.
    const double reach = box.radius + best.distance_m;
    if (reach <= 0 || (p - box.centre).squaredNorm() >= reach * reach) continue;
    queryBox(box, p, best);
  }
  return best;
}

// In the box's axes: inside, the nearest face (the largest of the three excesses |l| - half);
// outside, the clamped point.
void CapsuleContactShape::queryBox(const Box& box, const Vec3& p, ContactQuery& best) {
  const Vec3 local = box.axes.transpose() * (p - box.centre);
  const Vec3 excess = local.cwiseAbs() - box.half;
  int face = 0;
  const double deepest = excess.maxCoeff(&face);
  if (deepest <= 0) {
    if (deepest >= best.distance_m) return;
    best.distance_m = deepest;
    best.normal = local[face] >= 0 ? Vec3(box.axes.col(face)) : Vec3(-box.axes.col(face));
    best.point_m = p - deepest * best.normal;
    best.zone = box.zone;
    return;
  }
  const Vec3 nearest = box.centre + box.axes * local.cwiseMax(-box.half).cwiseMin(box.half);
  const Vec3 away = p - nearest;
  const double dist = away.norm();  // >= the largest excess, > 0
  if (dist >= best.distance_m) return;
  best.distance_m = dist;
  best.normal = away / dist;
  best.point_m = nearest;
  best.zone = box.zone;
}

CapsuleContactShape::SurfaceCoord CapsuleContactShape::coordOf(const Vec3& p, const ProfileHit& hit) const {
  SurfaceCoord c;
  if (p.y() != 0 || p.z() != 0) {
    c.azimuth_deg = std::atan2(p.z(), p.y()) * kRadToDeg;
    if (c.azimuth_deg <= -180) c.azimuth_deg = 180;  // atan2(-0, -y) is -180: the range is (-180, 180]
  }
  c.meridian_m = hit.edge->meridian0 + hit.t;
  return c;
}

CapsuleContactShape::SurfaceCoord CapsuleContactShape::unwrap(const Vec3& p) const {
  return coordOf(p, nearestOnProfile(halfPlane(p)));
}

std::vector<CapsuleContactShape::Band> CapsuleContactShape::bands() const {
  std::vector<Band> out;
  for (const Edge& e : m_edges) {
    const std::string& zone = m_zone_names[static_cast<size_t>(e.zone)];
    if (out.empty() || out.back().zone != zone) out.push_back({zone, e.meridian0, e.meridian0});
    out.back().to_m = e.meridian0 + e.length;
  }
  return out;
}

std::vector<CapsuleContactShape::Feature> CapsuleContactShape::features() const {
  std::vector<Feature> out;
  for (const Box& box : m_boxes) {
    Feature f;
    f.zone = m_zone_names[static_cast<size_t>(box.zone)];
    f.centre = unwrap(box.centre);
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 signs(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      const SurfaceCoord c = unwrap(box.centre + box.axes * signs.cwiseProduct(box.half));
      double dphi = c.azimuth_deg - f.centre.azimuth_deg;
      dphi -= 360 * std::round(dphi / 360);  // across the +-180 seam
      f.half_width_deg = std::max(f.half_width_deg, std::abs(dphi));
      f.half_height_m = std::max(f.half_height_m, std::abs(c.meridian_m - f.centre.meridian_m));
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace chutesim
