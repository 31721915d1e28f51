#include "core/bridle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace chutesim {
namespace {

// Relative to the longest leg: a point this far outside a ball is still within reach (round-off of
// the constructions below), a leg this close to its length is taut.
constexpr double kReachTolerance = 1e-9;
constexpr double kTautTolerance = 1e-6;

// Any unit vector perpendicular to unit e.
Vec3 perpendicular(const Vec3& e) {
  const Vec3 other = std::abs(e.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return e.cross(other).normalized();
}

// The point of the sphere (p, r) nearest q, for q outside the ball.
std::optional<Vec3> nearestOnSphere(const BridleLeg& leg, const Vec3& q) {
  const Vec3 d = q - leg.anchor_m;
  const double n = d.norm();
  if (!(n > leg.length_m)) return std::nullopt;  // inside the ball: this leg is not what stops the pull
  return leg.anchor_m + leg.length_m * d / n;
}

// The point of the circle where spheres a and b meet nearest q (the circle's centre m on the line
// of centres at a from a's anchor, radius h).
std::optional<Vec3> nearestOnCircle(const BridleLeg& a, const BridleLeg& b, const Vec3& q, double tol) {
  const Vec3 ab = b.anchor_m - a.anchor_m;
  const double d = ab.norm();
  if (!(d > tol)) return std::nullopt;  // concentric: the spheres meet everywhere or nowhere
  if (d > a.length_m + b.length_m + tol || d < std::abs(a.length_m - b.length_m) - tol) return std::nullopt;
  const Vec3 e = ab / d;
  const double along = (a.length_m * a.length_m - b.length_m * b.length_m + d * d) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, a.length_m * a.length_m - along * along));
  const Vec3 m = a.anchor_m + along * e;
  Vec3 w = (q - m) - (q - m).dot(e) * e;
  const double wn = w.norm();
  w = wn > tol ? Vec3(w / wn) : perpendicular(e);  // q on the axis: every point of the circle is as near
  return m + h * w;
}

// The two points where three spheres meet (trilateration in the frame of their anchors).
int threeSpheres(const BridleLeg& a, const BridleLeg& b, const BridleLeg& c, double tol, Vec3 out[2]) {
  const Vec3 ab = b.anchor_m - a.anchor_m, ac = c.anchor_m - a.anchor_m;
  const double d = ab.norm();
  if (!(d > tol)) return 0;
  const Vec3 ex = ab / d;
  const double i = ex.dot(ac);
  Vec3 ey = ac - i * ex;
  const double j = ey.norm();
  if (!(j > tol)) return 0;  // anchors in a line: a circle, found by the pairs
  ey /= j;
  const Vec3 ez = ex.cross(ey);
  const double ra = a.length_m, rb = b.length_m, rc = c.length_m;
  const double x = (ra * ra - rb * rb + d * d) / (2.0 * d);
  const double y = (ra * ra - rc * rc + i * i + j * j) / (2.0 * j) - i * x / j;
  const double z2 = ra * ra - x * x - y * y;
  if (z2 < -tol * std::max(ra, tol)) return 0;
  const double z = std::sqrt(std::max(0.0, z2));
  out[0] = a.anchor_m + x * ex + y * ey + z * ez;
  out[1] = a.anchor_m + x * ex + y * ey - z * ez;
  return 2;
}

}  // namespace

Bridle::Bridle(std::vector<BridleLeg> legs) : m_legs(std::move(legs)) {
  for (const BridleLeg& l : m_legs) m_scale_m = std::max(m_scale_m, l.length_m);
}

bool Bridle::withinReach(const Vec3& x) const {
  const double tol = kReachTolerance * m_scale_m;
  return std::all_of(m_legs.begin(), m_legs.end(),
                     [&](const BridleLeg& l) { return (x - l.anchor_m).norm() <= l.length_m + tol; });
}

// The projection lies on the boundary where one, two or three spheres are active (more meet at a
// point only by coincidence, and then any three of them give it): it is the candidate nearest the far
// end among those on every active set that are within reach of all the legs.
std::optional<Vec3> Bridle::confluence(const Vec3& far_end_m) const {
  if (m_legs.empty()) return std::nullopt;
  if (withinReach(far_end_m)) return far_end_m;
  const double tol = kReachTolerance * m_scale_m;
  std::optional<Vec3> best;
  double best_distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const std::optional<Vec3>& x) {
    if (!x || !withinReach(*x)) return;
    const double distance = (*x - far_end_m).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = x;
    }
  };
  const std::size_t n = m_legs.size();
  for (std::size_t i = 0; i < n; ++i) consider(nearestOnSphere(m_legs[i], far_end_m));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) consider(nearestOnCircle(m_legs[i], m_legs[j], far_end_m, tol));
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 points[2];
        const int found = threeSpheres(m_legs[i], m_legs[j], m_legs[k], tol, points);
        for (int p = 0; p < found; ++p) consider(points[p]);
      }
    }
  }
  return best;
}

std::array<double, kMaxBridleLegs> Bridle::legTensions(const Vec3& confluence_m, const Vec3& pull_N) const {
  std::array<double, kMaxBridleLegs> tension{};
  // The taut legs, and the unit vector from the confluence to each one's anchor.
  std::array<std::size_t, kMaxBridleLegs> taut{};
  std::array<Vec3, kMaxBridleLegs> toward{};
  std::size_t count = 0;
  for (std::size_t i = 0; i < m_legs.size() && i < kMaxBridleLegs; ++i) {
    const Vec3 d = m_legs[i].anchor_m - confluence_m;
    const double n = d.norm();
    if (n >= m_legs[i].length_m - kTautTolerance * m_scale_m && n > 0) {
      taut[count] = i;
      toward[count] = d / n;
      ++count;
    }
  }
  // Least squares on the taut set; a leg that would push is dropped (it goes slack) and the rest
  // solved again.
  using Columns = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, static_cast<int>(kMaxBridleLegs)>;
  using Values = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, static_cast<int>(kMaxBridleLegs), 1>;
  while (count > 0) {
    Columns e(3, static_cast<Eigen::Index>(count));
    for (std::size_t k = 0; k < count; ++k) e.col(static_cast<Eigen::Index>(k)) = toward[k];
    const Values t = e.completeOrthogonalDecomposition().solve(Vec3(-pull_N));
    Eigen::Index most_negative = 0;
    const double lowest = t.minCoeff(&most_negative);
    if (lowest >= 0) {
      for (std::size_t k = 0; k < count; ++k) tension[taut[k]] = t(static_cast<Eigen::Index>(k));
      break;
    }
    const auto drop = static_cast<std::size_t>(most_negative);
    for (std::size_t k = drop; k + 1 < count; ++k) {
      taut[k] = taut[k + 1];
      toward[k] = toward[k + 1];
    }
    --count;
  }
  return tension;
}

}  // namespace chutesim
