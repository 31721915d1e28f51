#pragma once
// The air's forces on a canopy body, as pure functions of plain numbers (the executive reads the
// state and applies the results; sim/canopy_forces.cpp). A canopy is a point of drag: its risers
// attach at its centre of mass, so the drag along its own air-relative velocity gives the
// attach-point damping of eq. 1 where the risers pull.
#include "core/vec.h"

namespace chutesim {

// Drag along the air-relative velocity v_rel (world, m/s) of magnitude speed:
//   F = -1/2 rho |v_rel| CdS v_rel   [N]
Vec3 canopyDrag(double density_kgpm3, double speed_mps, double drag_area_m2, const Vec3& v_rel_mps);

// Apparent (added) mass of the air the canopy carries: k_a rho (pi/6) D_p^3, with the projected
// diameter D_p growing as the square root of the drag area (inflation fraction f, clamped to
// [0, 1]): D_p = D_p,full sqrt(f). [kg]
double apparentMass(double coefficient, double density_kgpm3, double full_diameter_m, double inflation_fraction);

// The momentum per second given to the air entrained in one step of h seconds, as the apparent
// mass goes from before to after: entrained air starts at the air's velocity, so
//   m dv/dt = F - (dm_a/dt) v_rel,  and this returns (dm_a/dt) v_rel [N], to subtract from F.
Vec3 entrainedMomentumRate(double apparent_mass_before_kg, double apparent_mass_after_kg, double h_s,
                           const Vec3& v_rel_mps);

// Spin damping about the canopy's axis (its relative wind, unit vector `axis`): the air resists a
// spinning canopy, so the twist the risers pass to it is taken out of the system.
//   M = -(1/4 rho |v| CdS D_p^2 k) (omega . axis) axis   [N m]
// with D_p the projected diameter now and k the scene's dimensionless spin_damping.
Vec3 spinDampingTorque(double density_kgpm3, double speed_mps, double drag_area_m2, double projected_diameter_m,
                       double spin_damping, const Vec3& omega_world_radps, const Vec3& axis);

}  // namespace chutesim
