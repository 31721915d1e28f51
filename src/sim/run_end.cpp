// How a case ends, the last stage of Simulation::step: at its run-out after the release, at main
// inflation for an oracle trial, at max_time, at the surface (interpolated within the step that
// crossed it), or at a numerical fault; and the case record written once at the end.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/number_format.h"
#include "physics/physics_world.h"
#include "sim/fault_check.h"
#include "sim/canopy.h"
#include "sim/simulation.h"

namespace chutesim {

bool Simulation::endBeforeStep() {
  if (m_options.end_at_main_inflation && m_result.main_inflation_reached) {
    finish(Outcome::kCompleted, "");
    return true;
  }
  if (m_end_tick >= 0 && m_tick >= m_end_tick) {
    finish(Outcome::kCompleted, "");
    return true;
  }
  const SequenceSpec& sequence = m_model.scene.sequence;
  if (time() >= sequence.max_time_s) {
    finish(Outcome::kTimedOut, (sequence.end == RunEnd::kSplashdown ? "not landed by max_time "
                                                                     : "no release and run-out by max_time ") +
                                   formatNumber(sequence.max_time_s) + " s");
    return true;
  }
  return false;
}

bool Simulation::checkState() {
  const std::optional<BodyFault> fault = firstBodyFault(*m_world);
  if (!fault) return true;
  std::string name = "capsule";  // named only on a fault: the check runs every step
  for (const Canopy& c : m_canopies) {
    if (c.body == fault->body) name = c.label;
  }
  finish(Outcome::kNumericFault, "numeric fault at t = " + formatNumber(time()) + " s: body '" + name + "': " + fault->what);
  return false;
}

// Every run ends at the surface: the expected end with end = splashdown, an early one otherwise.
void Simulation::endAtSurface(const CapsuleSample& before) {
  const SequenceSpec& sequence = m_model.scene.sequence;
  if (m_sample.altitude() > sequence.surface_altitude_m) return;
  land(before);
  finish(Outcome::kCompleted, sequence.end == RunEnd::kSplashdown ? "" : "reached the surface");
}

// The CG's crossing of the surface, linearly between the samples before and after the step that
// crossed it: a fraction f of the step, the same fraction of the change in position and velocity.
void Simulation::land(const CapsuleSample& before) {
  const double surface = m_model.scene.sequence.surface_altitude_m;
  const CapsuleSample& after = m_sample;
  const double drop = before.position_m.z() - after.position_m.z();
  const double f = drop > 0.0 ? std::clamp((before.position_m.z() - surface) / drop, 0.0, 1.0) : 1.0;
  const Vec3 p = before.position_m + f * (after.position_m - before.position_m);
  const Vec3 v = before.velocity_mps + f * (after.velocity_mps - before.velocity_mps);
  m_result.landed = true;
  m_result.landing_time_s = before.t_s + f * (after.t_s - before.t_s);
  m_result.landing_vertical_speed_mps = -v.z();
  m_result.landing_horizontal_speed_mps = std::hypot(v.x(), v.y());
  m_result.landing_x_m = p.x();
  m_result.landing_y_m = p.y();
  m_result.events.push_back(Event{m_result.landing_time_s, "landing", "", surface,
                                  "vertical " + formatNumber(m_result.landing_vertical_speed_mps) + " m/s, horizontal " +
                                      formatNumber(m_result.landing_horizontal_speed_mps) + " m/s"});
}

void Simulation::finish(Outcome outcome, const std::string& diagnostic) {
  m_finished = true;
  m_result.outcome = outcome;
  m_result.diagnostic = diagnostic;
  m_result.steps = m_tick;
  m_result.end_time_s = time();
  countFrames();
  if (m_result.release_time_s >= 0 && !m_result.main_inflation_reached) {
    m_result.free_flight_s = time() - m_result.release_time_s;
  }
  m_result.apex_forward = m_result.release_time_s >= 0 && m_result.min_alpha_total_deg < 90.0;
  m_result.peak_tension.clear();
  for (const Canopy& c : m_canopies) {
    m_result.peak_tension.push_back({c.label, c.peak_tension_N, c.peak_tension_time_s, c.snatch, c.stage_loads, c.leg_peak_N});
  }
  m_contacts.writeInto(m_result);
  addEvent("end", "", diagnostic);
}

}  // namespace chutesim
