#pragma once
// What a scene describes, as plain structs in SI units (DESIGN.md convention 1: spec, validate,
// build). Every field has its default here; the reader fills from XML and records where each
// block came from, so that later checks can still name file and line.
//
// Frames:
//  - world: local flat-earth East-North-Up, origin on the sea surface; z is altitude.
//  - structural: the capsule's geometry frame. Origin at the heat-shield nose on the symmetry
//    axis, +x along the axis toward the apex (so heat-shield-forward flight is alpha_total =
//    180 deg), +z completing the paper's body axes (eq. 9). Attach points, the CG, the moment
//    reference point and the mesh are all given in this frame.
//  - body: structural axes translated to the CG (the inertia is given about the CG in body axes).
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/canopy_inflation.h"
#include "aero/capsule_aero.h"
#include "aero/dryden_turbulence.h"
#include "aero/wind_profile.h"
#include "core/bridle.h"
#include "core/source_loc.h"
#include "core/vec.h"
#include "scene/dispersion_spec.h"
#include "scene/mesh_placement.h"

namespace chutesim {

// Every vehicle number is the scene's: the grammar requires each, and no vehicle is assumed here
// (issue 18), so these default to zero.
struct VehicleSpec {
  std::string name = "capsule";
  double mass_kg = 0;
  Mat3 inertia_kgm2 = Mat3::Zero();  // about the CG, body axes
  CapsuleAeroSpec aero;  // tables, reference area and length, CG and moment reference point
  std::string mesh;      // mesh asset path (OBJ/STL/...), loaded with assimp; empty = none
  MeshPlacement mesh_placement;  // the file's coordinates in the structural frame
  SourceLoc loc;
  const Vec3& cg() const { return aero.cg_m; }
};

enum class ParachuteKind { kDrogue, kMainPilot, kMain };

// What starts a parachute's deployment.
enum class DeployTrigger {
  kAltitude,   // drogue mortar: capsule altitude below deploy_altitude_m
  kRelease,    // main pilot mortar: at the physical drogue release
  kExtraction, // main: extracted by its pilot (bag extraction when the pilot riser goes taut)
};

struct RiserSpec {
  double length_m = 0;               // unstretched, attach point to canopy confluence (required)
  double stiffness_Npm = 0;          // k of the whole riser (EA / L) (required)
  double damping_Nspm = 0;           // c of the whole riser (required)
  double twist_arm_m = 0.0;          // r^2 / L of its legs or lines: k_t = T twist_arm (0 = swivel)
  SourceLoc loc;
  // <line>: the riser as a line of segments that touches the capsule (issue 7), else two-point.
  struct Line {
    int segments = 60;
    double mass_per_length_kgpm = 0.1;
    double thickness_m = 0.04;
    double friction = 0.3;
    double drag_width_m = 0.05;
    double drag_coefficient = 1.2;
    double contact_threshold_N = 1000.0;
    SourceLoc loc;
  };
  std::optional<Line> line;
};

// One leg of a canopy's bridle (issue 18): from its anchor on the structure to the confluence the
// riser runs from (core/bridle.h).
struct BridleLegSpec {
  Vec3 anchor_m = Vec3::Zero();  // structural frame
  double length_m = 0;           // taut length, anchor to confluence
  SourceLoc loc;
};

struct ParachuteSpec {
  std::string name;                  // unique: "drogue", "main_pilot", "main"
  ParachuteKind kind = ParachuteKind::kDrogue;
  std::vector<Vec3> attach_m;        // structural frame, one per canopy (count = attach_m.size())
  RiserSpec riser;
  double canopy_mass_kg = 0;         // required
  double apparent_mass_coeff = 0.5;  // m_a = k_a rho (pi/6) D_p^3 at full inflation, scaled by inflation
  double nominal_diameter_m = 0;     // D0 (required)
  double inflated_diameter_ratio = 0.7;  // D_p / D0 of the fully open canopy
  double packed_drag_area_m2 = 0.1;  // CdS before line stretch (a bag or a packed canopy)
  double spin_damping = 0.0;         // C_spin: torque 1/4 rho V CdS D_p^2 C_spin omega about the canopy axis
  std::vector<StageSpec> stages;     // at least one; the last is full open
  DeployTrigger trigger = DeployTrigger::kAltitude;
  double deploy_altitude_m = 0;           // for kAltitude (required there)
  double mortar_speed_mps = 30.0;         // ejection speed relative to the capsule
  Vec3 mortar_direction = Vec3(1, 0, 0);  // structural frame, normalised by the reader
  // Per canopy, in attach order (issue 18): empty, or one entry per canopy. A direction replaces
  // mortar_direction; an altitude (NaN: none) replaces deploy_altitude_m.
  std::vector<Vec3> canopy_mortar_directions;
  std::vector<double> canopy_deploy_altitudes_m;
  // Per canopy, in attach order (issue 18): empty, or one list per canopy of its bridle's legs (a
  // canopy's empty list: its riser runs from its attach point). With legs, the attach point is
  // where the pack sits (mortar or bag) and the riser runs from the legs' confluence.
  std::vector<std::vector<BridleLegSpec>> canopy_legs;
  const std::vector<BridleLegSpec>& legs(std::size_t canopy) const {
    static const std::vector<BridleLegSpec> none;
    return canopy < canopy_legs.size() ? canopy_legs[canopy] : none;
  }
  // Its legs' geometry, anchors from `origin` (structural frame): the CG for the body's view.
  std::vector<BridleLeg> bridle(std::size_t canopy, const Vec3& origin) const {
    std::vector<BridleLeg> out;
    for (const BridleLegSpec& leg : legs(canopy)) out.push_back({leg.anchor_m - origin, leg.length_m});
    return out;
  }
  const Vec3& mortarDirection(std::size_t canopy) const {
    return canopy_mortar_directions.empty() ? mortar_direction : canopy_mortar_directions[canopy];
  }
  double deployAltitude(std::size_t canopy) const {
    return canopy < canopy_deploy_altitudes_m.size() && !std::isnan(canopy_deploy_altitudes_m[canopy])
               ? canopy_deploy_altitudes_m[canopy]
               : deploy_altitude_m;
  }
  // Main only: the bag sits here in the capsule until its pilot extracts it; the pilot riser runs
  // from the pilot to the bag (pilot riser length = that parachute's riser length).
  std::string extracted_by;               // name of the pilot parachute, for kExtraction
  SourceLoc loc;
};

// State of the capsule at the start of the run (before drogue mortar fire).
struct InitialStateSpec {
  double altitude_m = 0;               // required, as speed, flight path and alpha
  double speed_mps = 0;                // air-relative speed
  double flight_path_rad = 0;          // of the inertial velocity, negative down
  double heading_rad = 0.0;            // of the inertial velocity, clockwise from north
  double alpha_rad = 0;
  double beta_rad = 0.0;
  double bank_rad = 0.0;               // phi of eq. 2
  Vec3 rates_radps = Vec3::Zero();     // body p, q, r
  SourceLoc loc;
};

struct FailureSpec {
  std::string parachute;  // which parachute kind
  int index = 0;          // which one of them (0-based)
  // no_deploy: the canopy never leaves the capsule; riser_break: its riser breaks at load_N;
  // reefing_cut_fails: stage (1-based) never begins; late_disreef: stage begins delay_s late.
  std::string mode = "no_deploy";
  double load_N = 0;      // riser_break
  int stage = 0;          // reefing_cut_fails, late_disreef
  double delay_s = 0;     // late_disreef
  SourceLoc loc;
};

struct WindowSpec {
  double open_altitude_m = 0;          // the window opens below this altitude (a scene's <window> is
                                       // required: no vehicle's 8000 ft by default)...
  double open_min_time_s = 0.0;        // ...and no earlier than this long after drogue mortar fire
  double length_s = 5.0;               // the window closes this long after it opened
  SourceLoc loc;
};

// What ends a run that nothing else stops first (the surface, max_time or a fault).
enum class RunEnd {
  kRelease,     // run_after_release after the physical release
  kSplashdown,  // the capsule's CG reaching surface_altitude, under the mains
};

struct SequenceSpec {
  WindowSpec window;
  double release_latency_s = 0.070;    // command to cutters (paper III.A)
  double run_after_release_s = 20.0;   // the run ends this long after the physical release (kRelease)
  double max_time_s = 400.0;           // a run that has not ended by then is stopped as failed
  RunEnd end = RunEnd::kRelease;
  double surface_altitude_m = 0.0;     // world z of the sea or ground surface; every run ends there
  SourceLoc loc;
};

struct ReleaseSpec {
  std::string strategy = "time";      // time | baseline | modified | predictor | oracle
  double rate_hz = 40.0;              // flight-software rate (paper IV.D: 40, 10, 5 Hz)
  double trigger_pct = 35.0;          // baseline and modified RSS-rate trigger (paper III.A)
  double pitch_band_pct = 50.0;       // modified pitch-rate band (paper III.B)
  std::string pitch_direction = "decreasing";
  double fallback_after_s = 3.0;      // modified: baseline alone after this long in the window
  double predictor_step_s = 0.025;    // between the predictor's energies (one 40 Hz frame)
  int predictor_max_steps = 2000;
  double predictor_march_step_s = 0.1;  // predictor RK4 step, a whole number of predictor steps
  double latency_estimate_s = -1.0;   // predictor's latency bias; < 0: the sequence's latency
  double oracle_grid_s = 0.025;       // oracle: spacing of the release commands tried
  SourceLoc loc;
};

enum class NavMode { kPerfect, kWindUnaware };

struct NavigationSpec {
  NavMode mode = NavMode::kWindUnaware;  // the paper's default (IV.A): navigation does not know the wind
  Vec3 position_error_m = Vec3::Zero();  // constant per case (paper IV.C GPS-loss case), world ENU
  Vec3 velocity_error_mps = Vec3::Zero();
  SourceLoc loc;
};

struct IntegrationSpec {
  double step_s = 0.002;            // physics step
  int record_every = 5;             // record every Nth step to timeseries.csv
  SourceLoc loc;
};

// <impose>: a state imposed at an event (riser-contact stress cases); NaN = keep.
struct ImposeSpec {
  std::string event;
  double alpha_rad = std::numeric_limits<double>::quiet_NaN();
  double beta_rad = std::numeric_limits<double>::quiet_NaN();
  Vec3 rates_radps = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  SourceLoc loc;
};

struct ScenarioSpec {
  std::string path;  // the top scene file
  // SHA-256 of the scene after includes and overrides are merged (scene/scene_digest.h): what it
  // says, not where it was written, so the same scene from another folder has the same digest.
  std::string resolved_sha256;
  // The grammar's defaults the scene took, "sequence/window length = 5" (scene/defaults_taken.h).
  std::vector<std::string> defaults_taken;
  std::string title;
  VehicleSpec vehicle;
  std::vector<ParachuteSpec> parachutes;
  SequenceSpec sequence;
  ReleaseSpec release;
  NavigationSpec navigation;
  AtmosphereSpec atmosphere;
  WindSpec wind;
  TurbulenceSpec turbulence;
  InitialStateSpec initial;
  std::vector<FailureSpec> failures;
  std::optional<ImposeSpec> impose;
  IntegrationSpec integration;
  double gravity_mps2 = kStandardGravity;
  // Per-case Monte Carlo dispersions, applied in order by mc::disperse(); empty = nominal only.
  std::vector<DispersionSpec> dispersions;
};

}  // namespace chutesim
