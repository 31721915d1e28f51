// The air's loads, a stage of Simulation::step: the gust of this step, the capsule's table
// aerodynamics, and each canopy's drag, apparent mass and spin damping (aero/canopy_aero.h). The
// canopy's inflation advances here, so its stage changes (disreef) are logged here too.
#include <cmath>
#include <string>

#include "aero/canopy_aero.h"
#include "aero/dryden_turbulence.h"
#include "physics/physics_world.h"
#include "sim/canopy.h"
#include "sim/simulation.h"
#include "sim/world_builder.h"

namespace chutesim {

void Simulation::applyForces() {
  m_gust = m_turbulence->step(m_h, m_sample.airspeed_mps);
  // Riser lines' nodes see the air at the capsule (they span tens of metres: the same air). The
  // contact shape exists exactly when a riser is a line (sim/model.cpp), and testing it costs no
  // walk over the scene in the step.
  if (m_model.capsule_contact) m_world->setAir(m_sample.density_kgpm3, m_sample.wind_mean_mps + m_gust);
  applyCapsuleAero();
  const double t = time();
  for (Canopy& c : m_canopies) {
    if (c.body >= 0) applyCanopyAero(c, t);
  }
}

// Table aerodynamics about the CG, from the air-relative velocity (eq. 7 in full). The capsule has
// not moved since it was sampled (a mortar's impulse changes only its velocity), so the air at its
// altitude is the sample's; the velocity is read afresh.
void Simulation::applyCapsuleAero() {
  const BodyState st = m_world->body(m_capsule);
  const Vec3 v_air = st.velocity_mps - (m_sample.wind_mean_mps + m_gust);
  const Wrench w = m_model.aero.loads(st.orientation.conjugate() * v_air, st.omega_body(), m_sample.density_kgpm3,
                                      m_sample.speed_of_sound_mps);
  m_world->applyForce(m_capsule, st.orientation * w.force);
  m_world->applyTorque(m_capsule, st.orientation * w.moment);
}

// Drag along the canopy's own air-relative velocity (so the attach-point damping of eq. 1
// emerges), the apparent mass of the air it carries, and the damping of its spin.
void Simulation::applyCanopyAero(Canopy& c, double t) {
  const ParachuteSpec& spec = *c.spec;
  const BodyMotion st = m_world->motion(c.body);
  const double alt = st.position_m.z();
  const AirState air = m_model.atmosphere.at(alt);
  const Vec3 v_rel = st.velocity_mps - (m_model.wind.at(alt) + m_gust);
  const double speed = v_rel.norm();
  const int stage_before = c.inflation.stage();
  c.drag_area_m2 = c.inflation.dragArea(t, speed);
  if (c.inflation.stage() != c.loads_stage) {
    // A stage begins (line stretch or disreef): its opening load is referred to the q of the
    // forebody (the capsule) then, as opening-load factors are (Knacke, ch. 5).
    c.loads_stage = c.inflation.stage();
    c.stage_loads[static_cast<size_t>(c.loads_stage)].qbar_Pa = m_sample.qbar_Pa;
  }
  if (c.inflation.stage() != stage_before && stage_before >= 0) {
    addEvent("disreef", c.label, "stage " + std::to_string(c.inflation.stage() + 1) + " of " + std::to_string(spec.stages.size()));
  }
  const double full_diameter_m = spec.nominal_diameter_m * spec.inflated_diameter_ratio;
  Vec3 force = canopyDrag(air.density_kgpm3, speed, c.drag_area_m2, v_rel);
  const double ma = c.inflation.started()
                        ? apparentMass(spec.apparent_mass_coeff, air.density_kgpm3, full_diameter_m, c.inflation.filledFraction())
                        : 0.0;
  if (ma != c.apparent_mass_kg) {
    force -= entrainedMomentumRate(c.apparent_mass_kg, ma, m_h, v_rel);
    c.apparent_mass_kg = ma;
    setCanopyMass(*m_world, c.body, spec, ma);
  }
  m_world->applyForce(c.body, force);
  if (spec.spin_damping > 0 && speed > 0 && c.inflation.started()) {
    const double projected_diameter_m = full_diameter_m * std::sqrt(c.inflation.inflation());
    m_world->applyTorque(c.body, spinDampingTorque(air.density_kgpm3, speed, c.drag_area_m2, projected_diameter_m,
                                                   spec.spin_damping, st.omega_world_radps, v_rel / speed));
  }
}

}  // namespace chutesim
