// Riser lines (issue 7): the segmented riser against closed forms. The steady tension and stretch of
// a hanging weight (the same as the two-point riser's), the capstan equation over a fixed drum for
// several mu and theta, its convergence with the segment count, no false contact on a line pulled
// straight away, and no tunnelling when a slack line snaps taut round a drum at a snatch's speed.
// The line is driven directly (it is Bullet-free), its ends point masses integrated here.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/riser_line.h"
#include "test_budget.h"

using namespace chutesim;

namespace {


// An end of the line: a point mass (its own dynamics integrated here with the line's force), or a
// kinematic point moving at a fixed velocity (mass 0: the line cannot move it).
struct PointEnd {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  double mass_kg = 0;
  Vec3 force_N = Vec3::Zero();  // external, constant
  LineEnd end() const {
    LineEnd e;
    e.position_m = x;
    e.velocity_mps = v;
    if (mass_kg > 0) {
      e.acceleration_mps2 = force_N / mass_kg;
      e.point_inverse_mass = Mat3::Identity() / mass_kg;
    }
    return e;
  }
  void advance(double h, const Vec3& line_force) {
    if (mass_kg > 0) v += h * (force_N + line_force) / mass_kg;
    x += h * v;
  }
};

// The riser's per-length properties (a drogue riser's, scenes/base/cpas_parachutes.xml:
// 40 kN/m and 2 kN s/m over 30.5 m), on a line of length L.
RiserLineParams riserOfLength(double length_m, int segments) {
  RiserLineParams p;
  p.riser.length_m = length_m;
  p.riser.stiffness_Npm = 40000.0 * 30.5 / length_m;
  p.riser.damping_Nspm = 2000.0 * 30.5 / length_m;
  p.segments = segments;
  p.mass_per_length_kgpm = 0.1;
  p.drag_width_m = 0;
  return p;
}

struct CapstanResult {
  double ratio = 0;      // tension at the pulled end over tension at the held end
  double theta = 0;      // wrap angle, from the directions of the two free spans
  double min_gap_m = 1;  // closest any node came to the drum's surface (its centre line: R + radius)
  double normal_over_held = 0;  // the drum's total normal force over the held end's tension
};

// A line over a fixed drum (axis y, radius 0.5 m), wrapped by theta: end A goes straight down from
// the drum and is drawn down at 0.5 m/s (kinematic); end B, a 5 kg mass, leaves the drum along the
// tangent at the end of the wrap and is held back by 1 kN along that tangent. The line slides over
// the drum toward A; once steady, T_A / T_B = exp(mu theta).
CapstanResult runCapstan(double mu, double theta, int segments, double h_s) {
  const double R = 0.5, r_line = 0.01, Rc = R + r_line;
  const CylinderShape drum(Vec3::Zero(), Vec3::UnitY(), R, 2.0);
  std::vector<PlacedShape> shapes(1);
  shapes[0].shape = &drum;
  shapes[0].body = 0;
  const double span_a = 1.0, span_b = 3.0;
  const double length = span_a + Rc * theta + span_b;
  // The path: up from A to (Rc, 0, 0), round the drum to azimuth theta, out along the tangent.
  const Vec3 tangent_b(-std::sin(theta), 0, std::cos(theta));
  const Vec3 arc_end(Rc * std::cos(theta), 0, Rc * std::sin(theta));
  const auto along = [&](double s) -> Vec3 {
    if (s <= span_a) return Vec3(Rc, 0, -span_a + s);
    if (s <= span_a + Rc * theta) {
      const double phi = (s - span_a) / Rc;
      return Vec3(Rc * std::cos(phi), 0, Rc * std::sin(phi));
    }
    return arc_end + (s - span_a - Rc * theta) * tangent_b;
  };
  PointEnd a, b;
  a.x = along(0);
  a.v = Vec3(0, 0, -0.5);
  b.x = along(length);
  b.mass_kg = 5;
  b.force_N = 1000.0 * tangent_b;
  std::vector<Vec3> inner;
  for (int i = 1; i < segments; ++i) inner.push_back(along(length * i / segments));
  RiserLineParams p = riserOfLength(length, segments);
  p.friction = mu;
  p.thickness_m = 2.0 * r_line;
  RiserLine line(p, a.end(), b.end(), inner);
  CapstanResult out;
  // 2 s to settle (the 1 kN loads the line in ~0.1 s; its damping ratio is ~0.5), then 1 s averaged.
  const int settle = static_cast<int>(std::lround(2.0 / h_s)), measure = static_cast<int>(std::lround(1.0 / h_s));
  double sum_a = 0, sum_b = 0, sum_n = 0;
  for (int k = 0; k < settle + measure; ++k) {
    const LineForces& f = line.step(h_s, a.end(), b.end(), shapes, Vec3::Zero(), LineAir{});
    a.advance(h_s, f.end_a_N);
    b.advance(h_s, f.end_b_N);
    const RiserLineState s = line.lineState();
    for (size_t i = 1; i + 1 < s.points_m.size(); ++i) {
      out.min_gap_m = std::min(out.min_gap_m, drum.query(s.points_m[i]).distance_m - r_line);
    }
    if (k >= settle) {
      sum_a += s.tension_N.front();
      sum_b += s.tension_N.back();
      for (const NodeContact& c : s.contacts) sum_n += c.normal_N;
    }
  }
  out.ratio = sum_a / sum_b;
  out.normal_over_held = sum_n / sum_b;
  const RiserLineState s = line.lineState();
  const Vec3 first = (s.points_m[1] - s.points_m[0]).normalized();
  const size_t n = s.points_m.size();
  const Vec3 last = (s.points_m[n - 1] - s.points_m[n - 2]).normalized();
  out.theta = std::acos(std::clamp(first.dot(last), -1.0, 1.0));
  return out;
}

}  // namespace

TEST_CASE("riser line: a hanging weight has the two-point riser's steady tension and stretch") {
  // A 100 kg weight under a fixed point on a 10 m line, g = 9.80665. The line's own weight (0.1
  // kg/m) adds to the tension above the weight, and stretches the line by rho g L^2 / (2 EA).
  const double h = 2.5e-3, g = 9.80665, m = 100, L = 10;
  const RiserLineParams p = riserOfLength(L, 20);
  const double ea = p.riser.stiffness_Npm * L;
  PointEnd top, weight;
  weight.x = Vec3(0, 0, -L);
  weight.mass_kg = m;
  weight.force_N = Vec3(0, 0, -m * g);
  RiserLine line(p, top.end(), weight.end());
  for (int k = 0; k < 4000; ++k) {
    const LineForces& f = line.step(h, top.end(), weight.end(), {}, Vec3(0, 0, -g), LineAir{});
    weight.advance(h, f.end_b_N);
  }
  const RiserLineState s = line.lineState();
  // The line's mass is lumped at its N - 1 inner nodes, rho L / N each (the half segments at the
  // ends belong to the bodies there): segment j carries the weight and the N - 1 - j nodes below it.
  const int n = p.segments;
  const double node_weight = p.mass_per_length_kgpm * L / n * g;
  // Settled: after 10 s at a damping ratio of ~0.5 the transient is below 1e-9 of the load.
  CHECK(s.tension_N.back() == doctest::Approx(m * g).epsilon(1e-6));
  CHECK(s.tension_N.front() == doctest::Approx(m * g + (n - 1) * node_weight).epsilon(1e-6));
  // Stretch: the sum of T_j (L/N) / EA; with a massless line (the two-point riser) it is m g / k.
  const double stretch = -weight.x.z() - L;
  CHECK(stretch == doctest::Approx((m * g + 0.5 * (n - 1) * node_weight) / ea * L).epsilon(1e-6));
  CHECK(stretch == doctest::Approx(m * g / p.riser.stiffness_Npm).epsilon(0.01));  // the line weighs 1 % of the load
  CHECK(s.contacts.empty());
}

TEST_CASE("riser line: capstan equation T_out / T_in = exp(mu theta) over a fixed drum") {
  // Tolerance 1 %, from the two errors the convergence case below measures (mu 0.5, theta pi):
  // the step's, first order in h (backward Euler takes the contact normal at the start of the step
  // while the segments turn by h v / R over it), 0.35 % at 1 ms; and the polygon's, second order in
  // the turn per node (the discrete capstan of equal turns d differs from exp by
  // mu (1 + mu^2) theta d^2 / 12), under 0.1 % at 160 segments.
  const std::vector<double> mus = test::kFullStudy ? std::vector<double>{0.1, 0.3, 0.5} : std::vector<double>{0.5};
  const std::vector<double> thetas = test::kFullStudy ? std::vector<double>{std::numbers::pi / 3, std::numbers::pi / 2, std::numbers::pi}
                                                      : std::vector<double>{std::numbers::pi / 2};
  for (const double mu : mus) {
    for (const double theta : thetas) {
      CAPTURE(mu);
      CAPTURE(theta);
      const CapstanResult r = runCapstan(mu, theta, 160, 1e-3);
      CHECK(r.theta == doctest::Approx(theta).epsilon(0.02));
      CHECK(r.ratio == doctest::Approx(std::exp(mu * r.theta)).epsilon(0.01));
      // Sitting on the drum: the gap is the normal force over the contact stiffness (sub-mm).
      CHECK(r.min_gap_m > -1e-3);
    }
  }
}

TEST_CASE("riser line: the capstan error shrinks as the segments and the step are refined") {
  if (!test::kFullStudy) return;  // a study of 11 long cases: the Release suite's (test_budget.h)
  const double mu = 0.5;
  const auto error = [&](int n, double h) {
    const CapstanResult r = runCapstan(mu, std::numbers::pi, n, h);
    return std::log(r.ratio) - mu * r.theta;
  };
  // Segments at a fine step: the error falls with each halving.
  double previous = 1e9;
  for (const int n : {40, 80, 160}) {
    const double e = std::abs(error(n, 5e-4));
    CAPTURE(n);
    CAPTURE(e);
    CHECK(e < previous);
    previous = e;
  }
  // The step at 160 segments: the error falls with the step, about in proportion (first order), so
  // that the extrapolation to h = 0 from 1 ms and 0.5 ms, 2 e(h/2) - e(h), is within 0.2 %.
  const double e25 = error(160, 2.5e-3), e10 = error(160, 1e-3), e05 = error(160, 5e-4);
  CAPTURE(e25);
  CAPTURE(e10);
  CAPTURE(e05);
  CHECK(std::abs(e10) < std::abs(e25));
  CHECK(std::abs(e05) < std::abs(e10));
  CHECK(std::abs(2 * e05 - e10) < 0.002);
  // The contact force converges too: over the wrap the drum carries N = integral of T dtheta =
  // T_in (exp(mu theta) - 1) / mu in all; the error falls with the segments at a fine step.
  double previous_n = 1e9;
  for (const int n : {40, 80, 160}) {
    const CapstanResult r = runCapstan(mu, std::numbers::pi, n, 5e-4);
    const double e = std::abs(r.normal_over_held / ((std::exp(mu * r.theta) - 1) / mu) - 1);
    CAPTURE(n);
    CAPTURE(e);
    CHECK(e < previous_n);
    previous_n = e;
  }
  CHECK(previous_n < 0.01);
}

TEST_CASE("riser line: a line pulled straight away from a drum never touches it") {
  // The line leaves the drum's surface radially (5 cm off it) and its far end is snatched away at
  // 60 m/s: every node stays outside the contact reach, so no contact is ever made.
  const double h = 2.5e-3;
  const CylinderShape drum(Vec3::Zero(), Vec3::UnitY(), 0.5, 2.0);
  std::vector<PlacedShape> shapes(1);
  shapes[0].shape = &drum;
  shapes[0].body = 0;
  PointEnd a, b;
  a.x = Vec3(0.55, 0, 0);
  b.x = Vec3(10.5, 0, 0);
  b.v = Vec3(60, 0, 0);
  b.mass_kg = 36;
  RiserLine line(riserOfLength(10, 40), a.end(), b.end());
  double peak = 0;
  for (int k = 0; k < 800; ++k) {
    const LineForces& f = line.step(h, a.end(), b.end(), shapes, Vec3::Zero(), LineAir{});
    b.advance(h, f.end_b_N);
    const RiserLineState s = line.lineState();
    CHECK(s.contacts.empty());
    CHECK(f.on_shapes.empty());
    peak = std::max(peak, s.tension_N.front());
  }
  CHECK(peak > 1e4);  // the snatch did load the line
}

TEST_CASE("riser line: a slack line snapped taut round a drum at a snatch's speed does not pass through it") {
  // The line hangs slack in a loop under a fixed drum (ends above it, either side); its end B is
  // then yanked up and away at 60 m/s, so the loop is pulled up into the drum at tens of m/s (up
  // to ~6x the drum's radius of travel in a step would be needed to jump it). No node may ever be
  // inside the drum by more than the contact's recovery allowance plus its compliance (2.5 mm + 2.5
  // mm): a tunnelling node would be found at up to -0.5 m, or on the far side.
  const double h = 2.5e-3, R = 0.5;
  const CylinderShape drum(Vec3::Zero(), Vec3::UnitY(), R, 2.0);
  std::vector<PlacedShape> shapes(1);
  shapes[0].shape = &drum;
  shapes[0].body = 0;
  const int n = 60;
  RiserLineParams p = riserOfLength(8, n);
  PointEnd a, b;
  a.x = Vec3(-1.0, 0, 1.0);
  b.x = Vec3(1.0, 0, 1.0);
  b.mass_kg = 36;
  // A loop: down from A, under the drum 1 m below its surface, up to B (about the rest length).
  std::vector<Vec3> inner;
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double phi = std::numbers::pi * s;
    inner.push_back(Vec3(-std::cos(phi) * 1.0, 0, 1.0 - 2.5 * std::sin(phi)));
  }
  RiserLine line(p, a.end(), b.end(), inner);
  b.v = Vec3(30, 0, 52);  // 60 m/s up and out
  double worst = 1, peak_normal = 0;
  int touched = 0;
  for (int k = 0; k < 400; ++k) {
    const LineForces& f = line.step(h, a.end(), b.end(), shapes, Vec3::Zero(), LineAir{});
    b.advance(h, f.end_b_N);
    const RiserLineState s = line.lineState();
    for (size_t i = 1; i + 1 < s.points_m.size(); ++i) worst = std::min(worst, drum.query(s.points_m[i]).distance_m - 0.5 * p.thickness_m);
    touched += s.contacts.empty() ? 0 : 1;
    for (const NodeContact& c : s.contacts) peak_normal = std::max(peak_normal, c.normal_N);
    // Above the drum's axis every node stays on A's side or wraps over the top; none is found
    // inside the drum below its top (where a tunnelling node would sit).
  }
  CAPTURE(worst);
  CHECK(touched > 10);          // it did hit the drum and ride it
  CHECK(peak_normal > 1e3);
  CHECK(worst > -5e-3);
}

// A line paying out of its bag: each step solves the rows out of the bag only (end A, the nodes out
// and the last one leaving; physics/block_tridiagonal.h, `coupled`), and then all of them with end B
// once the bag is empty; its work (LineWork) counts exactly that.
TEST_CASE("riser line: a line paying out of its bag solves only the rows out of it, and counts them") {
  const int segments = 20;
  RiserLineParams p = riserOfLength(10.0, segments);
  p.stowed = true;
  PointEnd a, b;
  b.x = Vec3(0, 0, 0.01);
  b.v = Vec3(0, 0, 30.0);  // the bag, drawn away at 30 m/s (kinematic)
  RiserLine line(p, a.end(), b.end());
  const double h = 2.5e-3;
  LineWork before = line.work();
  bool saw_partial = false, saw_empty = false;
  for (int k = 0; k < 400; ++k) {
    line.step(h, a.end(), b.end(), {}, Vec3(0, 0, -9.80665), LineAir{});
    b.advance(h, Vec3::Zero());
    const LineWork now = line.work();
    const int stowed = line.lineState().stowed_nodes;
    const long long rows = stowed > 0 ? segments - stowed : segments + 1;
    CAPTURE(k);
    CHECK(now.steps == before.steps + 1);
    CHECK(now.solves > before.solves);
    CHECK(now.rows_solved - before.rows_solved == (now.solves - before.solves) * rows);
    saw_partial = saw_partial || (stowed > 0 && stowed < segments - 1);
    saw_empty = saw_empty || stowed == 0;
    before = now;
  }
  CHECK(saw_partial);
  CHECK(saw_empty);
}

// Cross-flow drag: a line held taut between two fixed points, without gravity, in a wind across
// it, takes the sag of a string under a uniform load w = 1/2 rho Cd d V^2 per length, w L^2 / (8 T)
// at mid-span (its nodes carry w L / N each, whose funicular polygon has its vertices on that
// parabola), with T the tension of the line's stretch plus the length the sag adds, 8 delta^2 /
// (3 L) (the parabolic cable's; Irvine, "Cable Structures", 1981, ch. 1). Wind along the line pulls
// it nowhere.
TEST_CASE("riser line: cross-flow drag sags a taut line as a uniform load, w L^2 / (8 T), and wind along it does not") {
  // A 0.1 % stretch between the ends (1.2 kN) and what the sag adds: T = 1.36 kN, a sag of 13 cm.
  const double rest = 20.0, span = 1.001 * rest;
  RiserLineParams p = riserOfLength(rest, 20);
  p.drag_width_m = 0.05;
  p.drag_coefficient = 1.2;
  PointEnd a, b;
  b.x = Vec3(span, 0, 0);
  const double rho = 1.2, wind = 10.0, h = 2.5e-3;
  const double w = 0.5 * rho * p.drag_coefficient * p.drag_width_m * wind * wind;  // N/m
  const double k = p.riser.stiffness_Npm;
  // The closed form, its tension and sag solved together (a fixed point, converged in a few rounds).
  double sag = 0, tension = 0;
  for (int round = 0; round < 50; ++round) {
    tension = k * (span + 8.0 * sag * sag / (3.0 * span) - rest);
    sag = w * span * span / (8.0 * tension);
  }
  const auto midNode = [&](const Vec3& wind_mps) {
    RiserLine line(p, a.end(), b.end());
    for (int step = 0; step < static_cast<int>(3.0 / h); ++step) {
      line.step(h, a.end(), b.end(), {}, Vec3::Zero(), LineAir{rho, wind_mps});
    }
    return line.lineState().points_m[10];
  };
  const Vec3 across = midNode(Vec3(0, wind, 0));
  MESSAGE("mid-span sag " << across.y() << " m, closed form " << sag << " m at T = " << tension << " N");
  // 1 %: what the closed form leaves out is of second order in the sag's slope at the ends
  // (4 delta / L = 2.6 %: the load's tilt off the line and the tension's change along it, 7e-4).
  // Measured 0.07 %.
  CHECK(across.y() == doctest::Approx(sag).epsilon(0.01));
  CHECK(std::abs(across.z()) < 1e-9);
  CHECK(std::abs(across.x() - 0.5 * span) < 1e-3 * sag);
  const Vec3 along = midNode(Vec3(wind, 0, 0));
  CHECK(std::abs(along.x() - 0.5 * span) < 1e-3 * sag);  // no drag along it, to push the nodes downwind
  CHECK(std::abs(along.y()) < 1e-9);
  CHECK(std::abs(along.z()) < 1e-9);
}
