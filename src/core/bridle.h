#pragma once
// The geometry of a multi-leg bridle (issue 18), shared by the scene's check and the physics: a
// canopy's riser runs from a confluence that one or more legs hold to the capsule, each leg from
// its anchor point on the structure. The legs are inextensible in tension and massless (their
// stretch is small beside the riser's, and in series with it: the riser's stiffness is that of the
// whole path), so the confluence is where the riser pulls it as far as the legs let it: the point
// of the intersection of the legs' balls |x - p_i| <= l_i nearest the riser's far end. That
// projection is unique (the set is convex) and continuous in the far end, and the legs' lines of
// action all pass through it, so the riser's force applied at the confluence is exactly the legs'
// forces on the structure, in force and in moment.
//
// The legs in force balance at the confluence (massless node): sum_i t_i e_i + F = 0 with e_i the
// unit vector from the confluence to anchor i and t_i >= 0 only on taut legs (|c - p_i| = l_i).
#include <array>
#include <optional>
#include <vector>

#include "core/vec.h"

namespace chutesim {

struct BridleLeg {
  Vec3 anchor_m = Vec3::Zero();  // on the structure, in the frame the bridle is used in
  double length_m = 0;
};

// A limit of the grammar (one <leg> per line of a real bridle; 3 and 4 are the usual counts).
constexpr std::size_t kMaxBridleLegs = 6;

class Bridle {
 public:
  explicit Bridle(std::vector<BridleLeg> legs);

  // The confluence for a riser whose far end is at `far_end_m`: the projection of it on the
  // intersection of the legs' balls (the far end itself when it is within every leg's reach). None
  // when the legs do not meet (no point is within reach of them all).
  std::optional<Vec3> confluence(const Vec3& far_end_m) const;

  // Each leg's tension for a force `pull_N` on the confluence at `confluence_m` (the riser's pull,
  // toward its far end), in leg order; slack legs carry 0. The least-squares balance on the taut
  // legs with the tensions kept nonnegative.
  std::array<double, kMaxBridleLegs> legTensions(const Vec3& confluence_m, const Vec3& pull_N) const;

  const std::vector<BridleLeg>& legs() const { return m_legs; }

 private:
  bool withinReach(const Vec3& x) const;
  std::vector<BridleLeg> m_legs;
  double m_scale_m = 0;  // the longest leg: the tolerances are relative to it
};

}  // namespace chutesim
