// The case's metrics after each physics step, a stage of Simulation::step: each riser's peak
// tension, its snatch and its stages' opening loads told apart (case_result.h, RiserPeak), and
// the minimum total angle of attack of eq. 32 in free flight.
#include <algorithm>

#include "core/number_format.h"
#include "physics/physics_world.h"
#include "physics/snatch_timing.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {
namespace {

// The snatch ends at a trough at most this fraction of its peak (trackLoads).
constexpr double kSnatchTroughFraction = 0.5;

}  // namespace

void Simulation::updateMetrics() {
  const double t = time();
  for (Canopy& c : m_canopies) {
    if (c.riser < 0) continue;
    // A riser that broke in this step's physics (failure riser_break) counts its last step's load.
    const bool broke = c.phase != CanopyPhase::kReleased && m_world->riserBroken(c.riser);
    if (!broke && !m_world->riserActive(c.riser)) continue;
    const RiserState riser = m_world->riser(c.riser);
    const double tension = riser.step_peak_N;
    if (tension > c.peak_tension_N) {
      c.peak_tension_N = tension;
      c.peak_tension_time_s = t;
    }
    // A bridle's legs share the riser's pull by the geometry at the step's end (physics_world.h).
    for (std::size_t i = 0; i < c.leg_peak_N.size() && i < static_cast<std::size_t>(riser.legs); ++i) {
      c.leg_peak_N[i] = std::max(c.leg_peak_N[i], riser.leg_share[i] * tension);
    }
    trackLoads(c, riser, t);
    if (broke) breakRiser(c, tension);
  }
  // eq. 32 minimum between release and the start of main first-stage inflation (paper IV.A).
  if (m_phase == FlightPhase::kFreeFlight) {
    const double a = m_sample.alpha_total_rad * kRadToDeg;
    if (a < m_result.min_alpha_total_deg) {
      m_result.min_alpha_total_deg = a;
      m_result.min_alpha_total_time_s = t;
    }
  }
}

// Failure riser_break: the physics took the riser in the substep its tension reached the break
// load (physics_world.h); the canopy flies off on its own, as a drogue does at release.
void Simulation::breakRiser(Canopy& c, double tension_N) {
  m_contacts.closeRiser(c.label);
  c.phase = CanopyPhase::kReleased;
  addEvent("riser_break", c.label, "at " + peopleNumber(tension_N) + " N");
}

void Simulation::trackLoads(Canopy& c, const RiserState& riser, double t) {
  const auto raise = [t](LoadPeak& p, double tension) {
    if (tension > p.tension_N) {
      p.tension_N = tension;
      p.time_s = t;
    }
  };
  // The snatch begins with the first pull at the riser's full length: a two-point riser pulls only
  // there; a line paying out of its bag, or laid in a bow by the air, pulls a little before, and its
  // snatch begins once its ends are at its length (snatch_timing.h).
  const double rest_m = c.spec->riser.length_m;
  const bool stretched = c.spec->riser.line ? (riser.end_b_m - riser.end_a_m).norm() >= rest_m * snatch::kReachFraction
                                            : riser.length_m >= rest_m * (1.0 - 1e-9);
  if (!c.pulled && !(riser.step_peak_N > 0 && stretched)) {
    // The riser's opening speed, kept until it first pulls: the snatch's c v (massless riser).
    const BodyState cap = m_world->body(m_capsule);
    const Vec3 axis = (riser.end_b_m - riser.end_a_m).normalized();
    // End A: the attach point, or a bridle's confluence (where the riser now leaves the capsule).
    const Vec3 end_a_velocity = c.legs_body.empty()
                                    ? cap.pointVelocity(c.attach_body)
                                    : Vec3(cap.velocity_mps + cap.omega_world_radps.cross(riser.end_a_m - cap.position_m));
    c.snatch.speed_mps = axis.dot(m_world->motion(c.body).velocity_mps - end_a_velocity);
  }
  if (!c.pulled && riser.step_peak_N > 0 && stretched) {
    c.pulled = true;
    c.snatching = true;
  }
  if (c.snatching) {
    // Over at the first trough after the peak, down to at most half of it: the pack or bag is up to
    // speed and the tension turns to follow the drag, or the riser went slack. (A line pulled
    // straight out of a bow ripples on the way up as its segments come into line: not a trough.)
    const bool turned = riser.tension_N > c.snatch_last_N && c.snatch_last_N < c.snatch.tension_N &&
                        c.snatch_last_N <= kSnatchTroughFraction * c.snatch.tension_N;
    c.snatch_last_N = riser.tension_N;
    if (!turned && riser.tension_N > 0) {
      raise(c.snatch, riser.step_peak_N);
      return;
    }
    c.snatching = false;
  }
  const int stage = c.inflation.stage();
  if (stage >= 0) raise(c.stage_loads[static_cast<size_t>(stage)], riser.step_peak_N);
}

}  // namespace chutesim
