#pragma once
// The capsule as a contact solid for riser lines (issue 7): a compound of convex pieces built from
// the mesh asset's groups (structural frame, metres), queried for the signed distance, outward
// normal, nearest surface point and zone of a point near it.
//
// The mesh's groups are its zones, named as the mesh names them (issue 18); no name is required,
// and what each group is comes from its geometry:
//  - a group whose vertices go all the way around +x about a centre on it is a surface of
//    revolution. In order of their lowest x, such groups are joined into one convex solid of
//    revolution for as long as the joined (x, rho) profile stays convex; where it would not, a new
//    piece starts (the shipped mesh gives three: heat shield with backshell, the forward bay cover,
//    the tunnel). They are separate because their union is not convex: the bay cover's ring stands
//    on the narrowing cone, and the tunnel on the bay cover's disc (a single hull would fill the
//    corner at the cone's top, up to 3 cm proud of the cone, and hide the step a riser can catch
//    on). They are queried together as one exact 2D profile: a profile edge is surface only where
//    mesh triangles lie on it, so the axis and the faces where two pieces meet (the cone's top, the
//    disc under the tunnel) are not, and a point inside comes out through the nearest real surface.
//  - a group off the axis whose vertices all lie on a piece's profile is a patch of that shell (the
//    shipped apex-side marker stripe): it shapes the profile and takes the zone of the nearest
//    revolved group of its piece.
//  - any other group is a solid off the axis made of closed boxes (the shipped attach fittings and
//    RCS pods), each box from its triangles' planes. The boxes sink into the shell; the union with
//    the revolved profile is the smallest signed distance of the pieces, exact outside the solid and
//    wherever a single piece holds the point.
// Zones: the revolved groups nose to lid, then the box groups in the mesh's order.
//
// Also an unwrapped picture of the surface for the contact map of a stress sweep: azimuth about
// +x and the arc length (meridian) along the revolved profile from the heat-shield nose to the
// tunnel lid's centre.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/vec.h"
#include "physics/capsule_zones.h"
#include "physics/contact_shape.h"

namespace chutesim {

class CapsuleContactShape final : public ContactShape {
 public:
  // `groups` are the mesh groups (as CapsuleZones takes them); a group without triangles is left
  // out. Throws std::invalid_argument when no group goes around the axis, or naming the group that
  // is unusable (one off the axis and off the shell that is not made of closed boxes, a revolved
  // group whose profile spans no area or is not convex in the (x, rho) plane).
  explicit CapsuleContactShape(const std::vector<ZoneTriangles>& groups);

  Vec3 boundCentre() const override { return m_bound_centre; }
  double boundRadius() const override { return m_bound_radius; }
  // Exact signed distance (m) to the revolved profile and to each box; the smallest wins. No
  // allocation; pieces whose bounding sphere is farther than the best so far are skipped.
  ContactQuery query(const Vec3& p) const override;
  // The mesh's names of the zones (the shipped mesh: heat_shield, backshell, forward_bay_cover,
  // tunnel_hatch, attach_fittings, rcs_pitch, rcs_yaw).
  const std::vector<std::string>& zoneNames() const override { return m_zone_names; }

  // A place on the unwrapped surface: azimuth about +x, atan2(z, y) in degrees in (-180, 180]
  // (0 on the axis), and the meridian arc length (m) from the heat-shield nose.
  struct SurfaceCoord {
    double azimuth_deg = 0;
    double meridian_m = 0;
  };
  // The coordinates of the revolved surface point nearest to p (boxes are ignored: a point on a box
  // maps to the shell under it). The meridian runs over the body's outer profile (heat shield,
  // shoulder, cone, forward bay ring and disc) and then the tunnel's (side, then lid).
  SurfaceCoord unwrap(const Vec3& p) const;

  // The meridian range (m) of each revolved zone, nose to lid, in order; contiguous, covering
  // [0, meridianLength()].
  struct Band {
    std::string zone;
    double from_m = 0, to_m = 0;
  };
  std::vector<Band> bands() const;

  // Each box, for drawing on the unwrapped map: its centre's coordinates and the half extents of
  // its corners' coordinates about it (degrees of azimuth, metres of meridian).
  struct Feature {
    std::string zone;
    SurfaceCoord centre;
    double half_width_deg = 0, half_height_m = 0;
  };
  std::vector<Feature> features() const;

  double meridianLength() const { return m_meridian_length; }  // m, nose to the lid's centre

 private:
  using Vec2 = Eigen::Vector2d;  // (x, rho), m

  // A surface edge of the revolved profile, from a to a + length * u, outward normal n (all in the
  // (x, rho) plane), starting `meridian0` metres along the meridian.
  struct Edge {
    Vec2 a, u, n;
    double length = 0, meridian0 = 0;
    int zone = -1;
  };
  // A convex piece of the profile: its edges' lines (n . q <= offset inside, surface or not) and a
  // bounding circle. Its surface edges are a contiguous run of m_edges.
  struct Line {
    Vec2 n;
    double offset = 0;
  };
  struct Piece {
    std::vector<Line> lines;
    size_t first_edge = 0, end_edge = 0;
    Vec2 centre = Vec2::Zero();
    double radius = 0;
  };
  // A box: centre, orthonormal axes (columns), half extents, bounding radius (the half diagonal).
  struct Box {
    Vec3 centre = Vec3::Zero();
    Mat3 axes = Mat3::Identity();
    Vec3 half = Vec3::Zero();
    double radius = 0;
    int zone = -1;
  };
  // The nearest surface edge of the revolved profile to q, and whether q is inside it.
  struct ProfileHit {
    const Edge* edge = nullptr;
    double t = 0;         // m along the edge to the nearest point
    double dist2 = 1e300; // m^2
    bool inside = false;
  };

  // Adds the revolved piece of `groups` (`what` names them in errors) and its surface edges;
  // returns its profile's vertices. `hull` classifies the edges, sampled at `azimuth_rad`.
  std::vector<Vec2> addRevolvedPiece(const std::vector<const ZoneTriangles*>& groups, const std::string& what,
                                     const CapsuleZones& hull, const std::vector<int>& hull_zone, double azimuth_rad);
  void addBoxes(const ZoneTriangles& group, int zone);
  ProfileHit nearestOnProfile(const Vec2& q) const;
  static void queryBox(const Box& box, const Vec3& p, ContactQuery& best);
  SurfaceCoord coordOf(const Vec3& p, const ProfileHit& hit) const;

  std::vector<std::string> m_zone_names;
  std::vector<Piece> m_pieces;  // nose to lid (the shipped mesh: body, forward bay cover, tunnel)
  std::vector<Edge> m_edges;    // every surface edge, in meridian order
  std::vector<Box> m_boxes;
  Vec3 m_bound_centre = Vec3::Zero();
  double m_bound_radius = 0;
  double m_meridian_length = 0;
};

}  // namespace chutesim
