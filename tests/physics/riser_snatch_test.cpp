// The two-point riser at line stretch: tension only on the end-of-step length, and a free snatch
// against the exact solution of the 1-D two-body spring-damper (issue 12).
#include <doctest/doctest.h>

#include <cmath>

#include "physics/physics_world.h"

using namespace chutesim;

namespace {

// Two bodies in vacuum on the x axis, the riser slack by `slack_m` and opening at `v0`: B (light)
// moves away from A (heavy).
struct Snatch {
  PhysicsWorld world{0.0};
  int a = -1, b = -1, riser = -1;
  Snatch(double m_a, double m_b, const RiserParams& p, double slack_m, double v0) {
    BodyDesc da;
    da.mass_kg = m_a;
    da.inertia_kgm2 = Mat3::Identity() * m_a;
    a = world.addBody(da);
    BodyDesc db;
    db.mass_kg = m_b;
    db.inertia_kgm2 = Mat3::Identity() * m_b;
    db.position_m = Vec3(p.length_m - slack_m, 0, 0);
    db.velocity_mps = Vec3(v0, 0, 0);
    b = world.addBody(db);
    riser = world.addRiser(a, Vec3::Zero(), b, Vec3::Zero(), p);
  }
};

// The exact tension of mu e'' + c e' + k e = 0 from e = 0, e' = v0 (underdamped), t after stretch.
double exactTension(double mu, double k, double c, double v0, double t) {
  const double wn = std::sqrt(k / mu), zeta = c / (2.0 * std::sqrt(k * mu));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta), decay = std::exp(-zeta * wn * t);
  const double e = v0 / wd * decay * std::sin(wd * t);
  const double de = v0 * decay * (std::cos(wd * t) - zeta * wn / wd * std::sin(wd * t));
  return k * e + c * de;
}

}  // namespace

TEST_CASE("riser: no tension while the end-of-step length is below the rest length") {
  // Many snatch speeds, slacks (the stretch falls anywhere in a step) and steps, and the rebound
  // after the snatch: a riser shorter than its length at the end of a (sub)step never pulls.
  const RiserParams p{30.5, 40000.0, 2000.0};
  int checked_slack = 0, checked_taut = 0;
  for (double v0 : {2.0, 10.0, 40.0, 80.0}) {
    CAPTURE(v0);
    for (double slack : {0.013, 0.31, 1.7}) {
      CAPTURE(slack);
      for (double h : {0.001, 0.0025, 0.005}) {
        CAPTURE(h);
        Snatch s(9300.0, 36.0, p, slack, v0);
        for (int i = 0; i < static_cast<int>(1.5 / h); ++i) {
          s.world.step(h);
          const RiserState r = s.world.riser(s.riser);
          // The catch rule ends a step at the rest length exactly, up to round-off.
          if (r.length_m < p.length_m * (1.0 - 1e-12)) {
            CHECK(r.tension_N == 0.0);
            ++checked_slack;
          } else if (r.tension_N > 0) {
            ++checked_taut;
          }
        }
      }
    }
  }
  // Both sides were exercised: slack approach and rebound, and the taut snatch.
  CHECK(checked_slack > 1000);
  CHECK(checked_taut > 1000);
}

TEST_CASE("riser: a free snatch follows the exact two-body spring-damper solution") {
  // The shipped drogue riser (k 40 kN/m, c 2 kN s/m) between the capsule (9300 kg) and the drogue
  // pack (36 kg) at 40 m/s, in vacuum, at the shipped 2.5 ms step; the stretch falls inside a step.
  const RiserParams p{30.5, 40000.0, 2000.0};
  const double m_a = 9300.0, m_b = 36.0, v0 = 40.0, slack = 0.37, h = 0.0025;
  const double mu = m_a * m_b / (m_a + m_b);
  const double t_stretch = slack / v0;
  Snatch s(m_a, m_b, p, slack, v0);
  double peak = 0, worst = 0, t = 0;
  for (int i = 0; i < 200; ++i) {
    s.world.step(h);
    t += h;
    const RiserState r = s.world.riser(s.riser);
    peak = std::max(peak, r.step_peak_N);
    const double tau = t - t_stretch;
    if (tau <= 0) {
      CHECK(r.tension_N == 0.0);
      continue;
    }
    const double exact = exactTension(mu, p.stiffness_Npm, p.damping_Nspm, v0, tau);
    if (exact <= 0) break;  // the rebound: from here the exact riser is slack too
    worst = std::max(worst, std::abs(r.tension_N - exact));
  }
  const double exact_peak = p.damping_Nspm * v0;  // at stretch, since c^2/mu > k: T falls from c v0
  MESSAGE("snatch peak " << peak << " N, exact " << exact_peak << " N; worst history error " << worst << " N");
  // Backward Euler on substeps of tau/100 (tau = mu/c = 17.9 ms) errs by about h_sub/tau = 1 % on the
  // peak and the history; 2 % is the bound.
  CHECK(peak == doctest::Approx(exact_peak).epsilon(0.02));
  CHECK(worst < 0.02 * exact_peak);
  // Momentum: after the snatch both move at the speed the exact solution gives them.
  const double vb = s.world.body(s.b).velocity_mps.x();
  const double va = s.world.body(s.a).velocity_mps.x();
  CHECK(m_a * va + m_b * vb == doctest::Approx(m_b * v0).epsilon(1e-9));
}

TEST_CASE("riser: the snatch peak converges with the step toward c v0") {
  // Without the fine substeps the peak would be low by about h/tau (12 % at 2.5 ms); with them it is
  // within 2 % at every step size up to 10 ms.
  const RiserParams p{30.5, 40000.0, 2000.0};
  for (double h : {0.0005, 0.0025, 0.01}) {
    CAPTURE(h);
    Snatch s(9300.0, 36.0, p, 0.5, 40.0);
    double peak = 0;
    for (int i = 0; i < static_cast<int>(0.5 / h); ++i) {
      s.world.step(h);
      peak = std::max(peak, s.world.riser(s.riser).step_peak_N);
    }
    MESSAGE("h " << h << " s: peak " << peak << " N");
    CHECK(peak == doctest::Approx(80000.0).epsilon(0.02));
  }
}
