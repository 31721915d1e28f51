#include "physics/riser_line.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/snatch_timing.h"

namespace chutesim {
namespace {

// The contact's normal spring, as a multiple of m / h^2 for a node of mass m: stiff enough that the
// gap closes to N / k_n (sub-millimetre at the loads of a snatch), while the system stays well
// conditioned in double precision (the segments alone contribute ~h^2 N k / m ~ 1e2 - 1e3).
constexpr double kContactStiffnessRatio = 1e4;
// A node is a contact candidate when its gap is within what it and the surface can close in two
// steps plus this margin (m).
constexpr double kContactMargin = 0.02;
// A node found inside a shell (one paid out of a bag that is passing through the capsule, or an
// imposed turn of the capsule) comes out at most this fast (m/s), instead of in one step with a
// force that would only reflect how deep it started: the gap the contact closes is clamped to
// -h times this (a limited Baumgarte recovery, as rigid-body engines do).
constexpr double kMaxRecoverySpeed = 1.0;
// Friction's regularisation: a stuck node creeps at most this fast (m/s).
constexpr double kStickSpeed = 1e-3;
// Re-solves per step for the taut segments, the pushing contacts and friction's estimates. For the
// first kFreeSolves, segments and contacts may join or leave the active sets; after that they may
// only join (so the sets grow and the search ends, at worst with a contact or a segment that pulls
// or pushes the wrong way for one step, instead of a node passing through a shell).
constexpr int kFreeSolves = 8;
constexpr int kMaxSolves = 40;
// Friction estimates that move by less than this fraction need no further re-solve.
constexpr double kFrictionSettled = 1e-2;
// The segments' springs are linearised about the end-of-step chords of the last solve (Newton's
// method on the backward-Euler step); the step is done when, on every pulling segment, the linear
// force differs from the exact end-of-step force by less than the force of this strain on the whole
// riser (k L0 times it: about 12 N on the drogue's). A segment turning by theta in a step is
// longer at its end than the linear model says by L theta^2 / 2: at a fine division (short L) and
// a whipping line, that error would otherwise be taken as stretch, one step after another.
constexpr double kLinearisationStrain = 1e-5;
// A segment within this fraction of its length of its rest length counts as taut (taut()).
constexpr double kTautMargin = 1e-9;

Mat3 outer(const Vec3& n) { return n * n.transpose(); }

// What a slack segment (one that does not pull) puts into the system.
const Vec3 kNoPull = Vec3::Zero();
const Mat3 kNoBlock = Mat3::Zero();

}  // namespace

RiserLine::RiserLine(const RiserLineParams& params, const LineEnd& a, const LineEnd& b) : m_params(params) {
  const int n = params.segments;
  if (n < 1) throw std::invalid_argument("riser line: segments must be at least 1");
  m_segment_length = params.riser.length_m / n;
  m_radius_m = 0.5 * params.thickness_m;
  m_node_mass = params.mass_per_length_kgpm * m_segment_length;
  if (n > 1 && !(m_node_mass > 0)) throw std::invalid_argument("riser line: an inner node needs a positive mass");
  m_k = params.riser.stiffness_Npm * n;
  m_c = params.riser.damping_Nspm * n;
  const size_t points = static_cast<size_t>(n) + 1;
  m_x.resize(points);
  m_v.resize(points);
  for (int i = 0; i <= n; ++i) {
    const double s = params.stowed && i > 0 ? 1.0 : static_cast<double>(i) / n;
    m_x[static_cast<size_t>(i)] = a.position_m + s * (b.position_m - a.position_m);
    m_v[static_cast<size_t>(i)] = a.velocity_mps + s * (b.velocity_mps - a.velocity_mps);
  }
  m_stowed = params.stowed ? n - 1 : 0;
  m_segments.resize(static_cast<size_t>(n));
  m_contacts.resize(points);
  m_prev_normal_N.assign(points, 0.0);
  m_prev_slip_mps.assign(points, 0.0);
  m_system.resize(n + 1);
  m_node_diag.assign(points, Mat3::Zero());
  m_node_rhs.assign(points, Vec3::Zero());
  m_coupling.assign(static_cast<size_t>(n), Mat3::Zero());
  m_length_m = pathLength();
}

RiserLine::RiserLine(const RiserLineParams& params, const LineEnd& a, const LineEnd& b, const std::vector<Vec3>& inner_m)
    : RiserLine(params, a, b) {
  if (params.stowed || static_cast<int>(inner_m.size()) != params.segments - 1) {
    throw std::invalid_argument("riser line: a laid line needs segments - 1 inner points and no bag");
  }
  for (size_t i = 0; i < inner_m.size(); ++i) {
    m_x[i + 1] = inner_m[i];
    m_v[i + 1].setZero();
  }
  m_length_m = pathLength();
}

// A node leaves the bag when the bag is a segment's length beyond the last node out; it leaves on
// the line from that node to the bag with that node's velocity: the bag strips the line off as it
// moves away (lines first), so the line laid out behind it is not thrown along with it and the
// snatch comes at line stretch, as with the two-point riser.
void RiserLine::payOut(const LineEnd& b) {
  while (m_stowed > 0) {
    const size_t last = static_cast<size_t>(deployedCount());  // 0 is end A
    const Vec3 d = b.position_m - m_x[last];
    const double dist = d.norm();
    if (dist <= m_segment_length) break;
    m_x[last + 1] = m_x[last] + d * (m_segment_length / dist);
    m_v[last + 1] = m_v[last];
    --m_stowed;
  }
}

// The line a bag strips leaves it at the bag's speed and is stopped by the line already out, so the
// line's end at the bag is pulled toward it by the momentum flux rho v^2, v the bag's speed away from
// that end (the pick-up force of a chain drawn off a heap: Cayley, "On a class of dynamical problems",
// Proc. R. Soc. 8, 1857). A node paid out takes its neighbour's velocity (payOut); this pull gives the
// line back, spread over the step, the momentum the node would have brought out of the bag, and holds
// the line laid out behind the bag against the air (without it the free end whips, the finer the
// line the faster, and the deployment does not converge with the segment count).
void RiserLine::payoutPull(const LineEnd& b) {
  m_payout_pull_N.setZero();
  const int deployed = deployedCount();
  if (m_stowed == 0 || deployed == 0) return;
  const size_t last = static_cast<size_t>(deployed);
  const Vec3 d = b.position_m - m_x[last];
  const double dist = d.norm();
  if (dist <= 1e-9) return;
  const Vec3 u = d / dist;
  const double v = std::max(u.dot(b.velocity_mps - m_v[last]), 0.0);
  m_payout_pull_N = m_params.mass_per_length_kgpm * v * v * u;
}

// A contact's fields are written whole when it becomes a candidate; only the flags are reset.
void RiserLine::findContacts(double h, const std::vector<PlacedShape>& shapes) {
  for (Contact& c : m_contacts) c.candidate = c.active = false;
  if (shapes.empty()) return;
  // Each shape's bounding sphere in world axes, placed once for all the nodes (the test below only
  // culls: a node it keeps is judged by the shape's own query).
  m_bound_centres_m.resize(shapes.size());
  for (size_t k = 0; k < shapes.size(); ++k) {
    m_bound_centres_m[k] = shapes[k].origin_m + shapes[k].rotation * shapes[k].shape->boundCentre();
  }
  const int deployed = deployedCount();
  for (int i = 1; i <= deployed; ++i) {
    const size_t ii = static_cast<size_t>(i);
    Contact& c = m_contacts[ii];
    for (size_t k = 0; k < shapes.size(); ++k) {
      const PlacedShape& ps = shapes[k];
      const double reach = kContactMargin + 2 * h * ((m_v[ii] - ps.velocity_mps).norm() + ps.turning_speed_mps);
      if ((m_x[ii] - m_bound_centres_m[k]).norm() - ps.shape->boundRadius() - m_radius_m > reach) continue;
      const Vec3 local = ps.rotation.transpose() * (m_x[ii] - ps.origin_m);
      const ContactQuery q = ps.shape->query(local);
      const double gap = std::max(q.distance_m - m_radius_m, -h * kMaxRecoverySpeed);
      if (gap > reach || (c.candidate && gap >= c.gap_m)) continue;
      c.candidate = true;
      c.body = ps.body;
      c.zone = q.zone;
      c.gap_m = gap;
      c.normal = ps.rotation * q.normal;
      c.point_shape = q.point_m;
      c.point_world = ps.origin_m + ps.rotation * q.point_m;
      c.surface_velocity = ps.velocity_mps + ps.omega_radps.cross(c.point_world - ps.cg_m) + h * ps.acceleration_mps2;
    }
    if (!c.candidate) continue;
    // Pushing if the gap would close over the step at the node's present velocity.
    c.active = c.gap_m + h * c.normal.dot(m_v[ii] - c.surface_velocity) < 0;
    const double slip = m_prev_slip_mps[ii];
    c.damper_Nspm = m_params.friction * m_prev_normal_N[ii] / std::max(slip, kStickSpeed);
  }
}

// What of an inner node's row holds over the whole step (its solves change only the segments'
// linearisation, the active sets and friction's estimates): its mass, the line's weight and momentum,
// the cross-flow drag, and the bag's pull on the last node out.
void RiserLine::prepareNodes(double h, const Vec3& gravity, const LineAir& air) {
  const int deployed = deployedCount();
  const Mat3 I = Mat3::Identity();
  const bool drag = air.density_kgpm3 > 0 && m_params.drag_width_m > 0;
  const double drag_per_speed = 0.5 * air.density_kgpm3 * m_params.drag_coefficient * m_params.drag_width_m * m_segment_length;
  for (int i = 1; i <= deployed; ++i) {
    const size_t ii = static_cast<size_t>(i);
    Mat3 d = m_node_mass * I;
    Vec3 r = m_node_mass * (m_v[ii] + h * gravity);
    // Cross-flow drag, as an implicit damper on the velocity across the line relative to the air:
    // h beta (I - u u^T), u along the line here (the chord between the node's neighbours), beta the
    // drag per unit of that velocity.
    if (drag) {
      const Vec3 chord = m_x[ii + 1] - m_x[ii - 1];
      const double cl = chord.norm();
      const Vec3 u = cl > 1e-9 ? Vec3(chord * (1.0 / cl)) : Vec3::Zero();  // none: all of it is across
      const Vec3 rel = m_v[ii] - air.wind_mps;
      const double hb = h * drag_per_speed * (rel - u * u.dot(rel)).norm();
      for (int row = 0; row < 3; ++row) {
        d(row, row) += hb * (1.0 - u(row) * u(row));
        for (int col = row + 1; col < 3; ++col) d(row, col) = d(col, row) = -hb * u(row) * u(col);
      }
      r += hb * (air.wind_mps - u * u.dot(air.wind_mps));
    }
    if (i == deployed && m_stowed > 0) r += h * m_payout_pull_N;
    m_node_diag[ii] = d;
    m_node_rhs[ii] = r;
  }
}

void RiserLine::assemble(double h, const LineEnd& a, const LineEnd& b) {
  const int n = m_params.segments;
  const int deployed = deployedCount();
  const double kn = kContactStiffnessRatio * m_node_mass / (h * h);
  const Mat3 I = Mat3::Identity();
  // The segments' spring force at the start of the step, their implicit blocks h K, and the
  // coupling -h K they put between their two points' rows.
  const auto pull = [&](int j) -> const Vec3& {
    const Segment& s = m_segments[static_cast<size_t>(j)];
    return s.active ? s.pull : kNoPull;
  };
  const auto block = [&](int j) -> const Mat3& {
    const Segment& s = m_segments[static_cast<size_t>(j)];
    return s.active ? s.a : kNoBlock;
  };
  for (int j = 0; j < n; ++j) m_coupling[static_cast<size_t>(j)] = -h * block(j);
  // End A (row 0) and end B (row n): v' = v + h a + h W F(v').
  {
    const Mat3 wa = h * a.point_inverse_mass * block(0);
    m_system.diag(0) = I + wa;
    m_system.upper(0) = -wa;
    m_system.rhs(0) = a.velocity_mps + h * a.acceleration_mps2 + h * a.point_inverse_mass * pull(0);
  }
  {
    const Mat3 wb = h * b.point_inverse_mass * block(n - 1);
    m_system.diag(n) = I + wb;
    m_system.lower(n) = -wb;
    m_system.rhs(n) = b.velocity_mps + h * b.acceleration_mps2 - h * b.point_inverse_mass * pull(n - 1);
  }
  for (int i = 1; i < n; ++i) {
    const size_t ii = static_cast<size_t>(i);
    if (i > deployed) {  // in the bag: moves with it
      m_system.diag(i) = I;
      m_system.lower(i).setZero();
      m_system.upper(i).setZero();
      m_system.rhs(i) = b.velocity_mps + h * b.acceleration_mps2;
      continue;
    }
    const Mat3& below = m_coupling[ii - 1];
    const Mat3& above = m_coupling[ii];
    Mat3 d = m_node_diag[ii] - (below + above);
    Vec3 r = m_node_rhs[ii] + h * (pull(i) - pull(i - 1));
    const Contact& c = m_contacts[ii];
    if (c.active) {
      const Mat3 nn = outer(c.normal);
      const Mat3 tangent = I - nn;
      d += (h * h * kn) * nn + (h * c.damper_Nspm) * tangent;
      r += -h * kn * c.gap_m * c.normal + (h * h * kn) * (nn * c.surface_velocity) +
           (h * c.damper_Nspm) * (tangent * c.surface_velocity);
    }
    m_system.diag(i) = d;
    m_system.lower(i) = below;
    m_system.upper(i) = above;
    m_system.rhs(i) = r;
  }
}

// After a solve: which segments would pull and which contacts push with these velocities, and
// friction's new estimates. True if anything moved enough to solve again.
bool RiserLine::updateActiveSets(double h, bool may_leave) {
  bool changed = false;
  for (size_t j = 0; j < m_segments.size(); ++j) {
    Segment& s = m_segments[j];
    if (!s.exists) continue;
    const Vec3 dv = m_solution[j + 1] - m_solution[j];
    const double length = (s.start + h * dv).norm();  // at the end of the step
    const bool pulls = taut(s, h, length) || (s.active && !may_leave);
    if (pulls != s.active) changed = true;
    s.active = pulls;
  }
  const double kn = kContactStiffnessRatio * m_node_mass / (h * h);
  for (size_t i = 0; i < m_contacts.size(); ++i) {
    Contact& c = m_contacts[i];
    if (!c.candidate) continue;
    const Vec3 rel = m_solution[i] - c.surface_velocity;
    const double normal = -kn * (c.gap_m + h * c.normal.dot(rel));
    const bool pushes = normal > 0 || (c.active && !may_leave);
    const bool was_active = c.active;
    if (pushes != c.active) changed = true;
    c.active = pushes;
    // Friction's estimate moves only with a normal force the contact itself carried in this solve
    // (a trial force of a contact that was off is not one: it would overshoot and cycle).
    if (!pushes || !was_active) continue;
    const double slip = (rel - c.normal * c.normal.dot(rel)).norm();
    const double damper = m_params.friction * std::max(normal, 0.0) / std::max(slip, kStickSpeed);
    if (may_leave && std::abs(damper - c.damper_Nspm) > kFrictionSettled * std::max(damper, c.damper_Nspm)) changed = true;
    c.damper_Nspm = std::max(damper, 0.0);
  }
  return changed;
}

const LineForces& RiserLine::step(double h, const LineEnd& a, const LineEnd& b, const std::vector<PlacedShape>& shapes,
                                  const Vec3& gravity, const LineAir& air) {
  const int n = m_params.segments;
  const size_t nn = static_cast<size_t>(n);
  m_x[0] = a.position_m;
  m_v[0] = a.velocity_mps;
  m_x[nn] = b.position_m;
  m_v[nn] = b.velocity_mps;
  for (int i = deployedCount() + 1; i < n; ++i) {
    m_x[static_cast<size_t>(i)] = b.position_m;
    m_v[static_cast<size_t>(i)] = b.velocity_mps;
  }
  const bool was_stowed = m_stowed > 0;
  payOut(b);
  m_snatch_left_s = std::max(m_snatch_left_s - h, 0.0);
  if (reachesLength(h, a, b) || (was_stowed && m_stowed == 0)) {
    m_tau_s = snatchTimeConstant(a, b);
    m_snatch_left_s = snatch::kTimeConstants * m_tau_s;
  }
  const int deployed = deployedCount();
  payoutPull(b);
  for (int j = 0; j < n; ++j) {
    Segment& s = m_segments[static_cast<size_t>(j)];
    const size_t jj = static_cast<size_t>(j);
    // Only a segment that exists and pulls is read (its chord and linearisation written below).
    s.active = false;
    s.tension_N = 0;
    s.exists = j < deployed || (j == deployed && m_stowed == 0);
    if (!s.exists) continue;
    s.start = m_x[jj + 1] - m_x[jj];
    const double length = s.start.norm();
    if (length <= 1e-9) {
      s.exists = false;
      continue;
    }
    s.start_length = length;
    linearise(s, h, Vec3::Zero());
    s.active = taut(s, h, (s.start + h * (m_v[jj + 1] - m_v[jj])).norm());  // at the present velocities
  }
  findContacts(h, shapes);
  // While the bag holds nodes, they and end B move with the bag and couple to nothing (assemble()).
  const int coupled = m_stowed > 0 ? deployed + 1 : n + 1;
  ++m_work.steps;
  prepareNodes(h, gravity, air);
  const auto solveOnce = [&] {
    assemble(h, a, b);
    m_system.solve(m_solution, coupled);
    ++m_work.solves;
    m_work.rows_solved += coupled;
  };
  for (int solve = 0; solve < kMaxSolves; ++solve) {
    solveOnce();
    const bool sets_moved = updateActiveSets(h, solve + 1 < kFreeSolves);
    if (!sets_moved && linearisationHolds(h)) break;
    relinearise(h);
    if (solve + 1 == kMaxSolves) solveOnce();  // the last sets found are the ones used: solve once more with them
  }
  finish(h);
  twist(h, a, b);
  m_length_m = pathLength();
  return m_forces;
}

// Whether the chord between the ends, short of snatch::kReachFraction of the length now, gets there
// over the step at the ends' present velocities and accelerations.
bool RiserLine::reachesLength(double h, const LineEnd& a, const LineEnd& b) const {
  const double reach = snatch::kReachFraction * m_params.riser.length_m;
  const Vec3 chord = b.position_m - a.position_m;
  if (chord.norm() >= reach) return false;
  const Vec3 free_end = chord + h * (b.velocity_mps - a.velocity_mps + h * (b.acceleration_mps2 - a.acceleration_mps2));
  return free_end.norm() >= reach;
}

// Whether the last of the line leaves the bag over the step (line stretch at the bag's end, where a
// line laid in a bow snatches first): the bag, at its present velocity and acceleration, gets as
// far from the last node out as the line still in it.
bool RiserLine::paysOutLast(double h, const LineEnd& b) const {
  if (m_stowed == 0) return false;
  const Vec3 bag = b.position_m + h * (b.velocity_mps + h * b.acceleration_mps2);
  return (bag - m_x[static_cast<size_t>(deployedCount())]).norm() > m_stowed * m_segment_length;
}

// The snatch's axial time constant with the ends' inverse masses along the chord (the line's own
// mass is left out: it only slows the snatch).
double RiserLine::snatchTimeConstant(const LineEnd& a, const LineEnd& b) const {
  const Vec3 chord = b.position_m - a.position_m;
  const double length = chord.norm();
  const Vec3 u = length > 1e-9 ? Vec3(chord / length) : Vec3::UnitX();
  return snatch::timeConstant(m_params.riser, u.dot((a.point_inverse_mass + b.point_inverse_mass) * u));
}

double RiserLine::stepWanted(double h, const LineEnd& a, const LineEnd& b) const {
  double tau = m_snatch_left_s > 0 ? m_tau_s : 0;
  if (tau == 0 && (reachesLength(h, a, b) || paysOutLast(h, b))) tau = snatchTimeConstant(a, b);
  return tau > 0 ? std::min(h, tau / snatch::kSubstepsPerTimeConstant) : h;
}


void RiserLine::finish(double h) {
  const int n = m_params.segments;
  const int deployed = deployedCount();
  m_forces.on_shapes.clear();
  m_touching.clear();
  m_forces.end_a_N.setZero();
  m_forces.end_b_N.setZero();
  for (size_t j = 0; j < m_segments.size(); ++j) {
    Segment& s = m_segments[j];
    s.tension_N = 0;
    if (!s.active) continue;
    const Vec3 force = s.pull + s.a * (m_solution[j + 1] - m_solution[j]);  // on point j, as solved
    s.tension_N = std::max(s.n.dot(force), 0.0);
    if (j == 0) m_forces.end_a_N = force;
    if (static_cast<int>(j) == n - 1) m_forces.end_b_N = -force;
  }
  const double kn = kContactStiffnessRatio * m_node_mass / (h * h);
  for (int i = 1; i <= deployed; ++i) {
    const size_t ii = static_cast<size_t>(i);
    Contact& c = m_contacts[ii];
    m_prev_normal_N[ii] = 0;
    m_prev_slip_mps[ii] = 0;
    if (c.active) {
      const Vec3 rel = m_solution[ii] - c.surface_velocity;
      const Vec3 slip = rel - c.normal * c.normal.dot(rel);
      c.normal_N = std::max(-kn * (c.gap_m + h * c.normal.dot(rel)), 0.0);
      c.slip_mps = slip.norm();
      c.friction_N = c.damper_Nspm * c.slip_mps;
      m_prev_normal_N[ii] = c.normal_N;
      m_prev_slip_mps[ii] = c.slip_mps;
      const Vec3 on_node = c.normal_N * c.normal - c.damper_Nspm * slip;
      m_forces.on_shapes.push_back({c.body, c.point_world, -on_node});
      NodeContact nc;
      nc.node = i;
      nc.body = c.body;
      nc.zone = c.zone;
      nc.point_shape_m = c.point_shape;
      nc.point_world_m = c.point_world;
      nc.normal_N = c.normal_N;
      nc.friction_N = c.friction_N;
      nc.slip_mps = c.slip_mps;
      m_touching.push_back(nc);
    }
    m_v[ii] = m_solution[ii];
    m_x[ii] += h * m_solution[ii];
  }
}

// A segment's tension at the end of the step, at end length l' (riser_line.h): the spring on the
// end-of-step stretch and the damper on the length gained over the step, l' - l (s.start_length):
//   T(l') = k (l' - L0/N) + c (l' - l) / h.
double RiserLine::tensionAt(const Segment& s, double h, double end_length_m) const {
  return m_k * (end_length_m - m_segment_length) + m_c * (end_length_m - s.start_length) / h;
}

// The segment's force on point j, T(|d'|) d'/|d'| with d' = start + h dv', linearised about the
// end-of-step chord d_lin = start + h dv_lin (Newton's point), with its Jacobian there
//   K = (k + c/h) n n^T + (T / l)(I - n n^T)   (the second term the geometric stiffness, T >= 0):
//   force on point j = T n + h K (dv' - dv_lin) = pull + a dv'.
// About the start of the step (dv_lin = 0) this is the first solve's linearisation (riser_line.h).
void RiserLine::linearise(Segment& s, double h, const Vec3& dv_lin) const {
  const Vec3 chord = s.start + h * dv_lin;
  const double length = chord.norm();
  if (length <= 1e-9) return;  // the ends meet: keep the last linearisation (a slack segment)
  const double inverse_length = 1.0 / length;
  s.n = chord * inverse_length;
  const double tension = tensionAt(s, h, length);
  // h K = alpha n n^T + beta I: beta the geometric stiffness's, alpha the axial's less it.
  const double beta = h * std::max(tension, 0.0) * inverse_length;
  const double alpha = (h * m_k + m_c) - beta;
  for (int r = 0; r < 3; ++r) {
    const double an = alpha * s.n(r);
    s.a(r, r) = an * s.n(r) + beta;
    for (int c = r + 1; c < 3; ++c) s.a(r, c) = s.a(c, r) = an * s.n(c);
  }
  s.pull = tension * s.n - s.a * dv_lin;
}

// Taut at the end of the step, at end length l': stretched, and pulling. A segment at its rest
// length to within kTautMargin counts as taut (a line laid straight at its length, as a bag strips
// it, takes up a pull at once along all of it; its force at that margin is below k_seg times it).
bool RiserLine::taut(const Segment& s, double h, double end_length_m) const {
  const double margin = kTautMargin * m_segment_length;
  return end_length_m - m_segment_length > -margin && tensionAt(s, h, end_length_m) > -m_k * margin;
}

void RiserLine::relinearise(double h) {
  for (size_t j = 0; j < m_segments.size(); ++j) {
    Segment& s = m_segments[j];
    if (s.exists) linearise(s, h, m_solution[j + 1] - m_solution[j]);
  }
}

// Whether the last solve's linear forces are those of the end-of-step chords it reached, on every
// pulling segment, to within kLinearisationStrain.
bool RiserLine::linearisationHolds(double h) const {
  const double tolerance_N = kLinearisationStrain * m_params.riser.stiffness_Npm * m_params.riser.length_m;
  for (size_t j = 0; j < m_segments.size(); ++j) {
    const Segment& s = m_segments[j];
    if (!s.active) continue;
    const Vec3 dv = m_solution[j + 1] - m_solution[j];
    const Vec3 chord = s.start + h * dv;
    const double length = chord.norm();
    if (length <= 1e-9) continue;
    const Vec3 exact = (tensionAt(s, h, length) / length) * chord;
    if ((exact - (s.pull + s.a * dv)).squaredNorm() > tolerance_N * tolerance_N) return false;
  }
  return true;
}

void RiserLine::twist(double h, const LineEnd& a, const LineEnd& b) {
  m_forces.twist_torque_Nm = 0;
  const Vec3 chord = m_x.back() - m_x.front();
  const double length = chord.norm();
  if (length <= 1e-9) return;
  const Vec3 u = chord / length;
  m_forces.twist_axis = u;
  const double rate = u.dot(b.omega_radps - a.omega_radps);
  m_twist_rad += h * rate;
  if (m_stowed > 0) return;
  const double tension = 0.5 * (m_segments.front().tension_N + m_segments.back().tension_N);
  const double kt = tension * m_params.riser.twist_arm_m;
  if (!(kt > 0)) return;
  const double wt = u.dot(a.inverse_inertia * u) + u.dot(b.inverse_inertia * u);
  m_forces.twist_torque_Nm = kt * (m_twist_rad + h * rate) / (1 + kt * h * h * wt);
}

RiserState RiserLine::state() const {
  RiserState s;
  s.tension_N = m_segments.front().tension_N;
  s.taut = s.tension_N > 0 || m_segments.back().tension_N > 0;
  s.twist_rad = m_twist_rad;
  s.twist_torque_Nm = m_forces.twist_torque_Nm;
  s.end_a_m = m_x.front();
  s.end_b_m = m_x.back();
  s.length_m = m_length_m;
  return s;
}

// The length along the line out of the bag, then on to the bag (before all of it is out, this is
// shorter than the rest length: no line stretch before the last node leaves).
double RiserLine::pathLength() const {
  double length = 0;
  const size_t out = static_cast<size_t>(m_stowed > 0 ? deployedCount() : m_params.segments);
  for (size_t i = 0; i < out; ++i) length += (m_x[i + 1] - m_x[i]).norm();
  if (m_stowed > 0) length += (m_x.back() - m_x[out]).norm();
  return length;
}

RiserLineState RiserLine::lineState() const {
  RiserLineState s;
  s.points_m = m_x;
  s.stowed_nodes = m_stowed;
  s.tension_N.reserve(m_segments.size());
  for (const Segment& seg : m_segments) s.tension_N.push_back(seg.tension_N);
  s.contacts = m_touching;
  return s;
}

}  // namespace chutesim
