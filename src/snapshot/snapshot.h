#pragma once
// A run as the executive records it for drawing: plain snapshots (DESIGN.md convention 10), in a
// module of their own that the executive (src/sim) fills and the renderer (render/) reads, so that
// neither depends on the other. No Bullet, no model: any recorded run can be rendered later from its
// snapshots.csv. World axes are
// ENU (x east, y north, z up), metres; attitudes are body (structural frame) to world.
#include <string>
#include <vector>

#include "core/vec.h"

namespace chutesim {

enum class CanopyKind { kDrogue, kMainPilot, kMain };

struct CanopySnapshot {
  std::string label;          // e.g. "drogue_1"
  CanopyKind kind = CanopyKind::kDrogue;
  bool present = false;       // its body exists (mortar fired or bag extracted)
  bool released = false;      // drogue cut away: drawn drifting off, its riser gone
  Vec3 position_m = Vec3::Zero();
  Vec3 air_velocity_mps = Vec3::Zero();  // the canopy's mouth faces into it (the apex points downwind)
  double inflation = 0;       // 0 (bag / packed) .. 1 (fully open at the last stage)
  double diameter_m = 0;      // projected diameter now
  double full_diameter_m = 0; // projected diameter fully open
  bool reefed = false;        // an earlier stage than the last
};

struct RiserSnapshot {
  std::string label;          // the canopy it belongs to
  bool active = false;
  Vec3 end_a_m = Vec3::Zero();   // capsule (or bag) end, world
  Vec3 end_b_m = Vec3::Zero();   // canopy end, world
  double rest_length_m = 0;      // unstretched length: when |b - a| < it the riser is slack
  double tension_N = 0;
  bool taut = false;
  // A riser line (issue 7): its points from end a to end b, the tension of each segment between
  // them, and which points touch the capsule now; empty for a two-point riser.
  std::vector<Vec3> line_m;
  std::vector<double> segment_tension_N;
  std::vector<unsigned char> touching;
  // A bridle (issue 18): its legs run straight from these anchors (world) to end a, the confluence;
  // empty without one. Given whether or not the riser is active (the anchors are the capsule's).
  std::vector<Vec3> leg_anchors_m;
};

struct Snapshot {
  double t_s = 0;
  std::string phase;          // pre_deploy, drogue_deploy, drogue_ride, window, free_flight, main_inflation
  Vec3 capsule_position_m = Vec3::Zero();
  Quat capsule_attitude = Quat::Identity();
  Vec3 capsule_cg_body_m = Vec3::Zero();   // the CG in the structural frame: the mesh is drawn about it
  double altitude_m = 0;
  double airspeed_mps = 0;
  double alpha_deg = 0, beta_deg = 0, alpha_total_deg = 180;
  Vec3 rates_dps = Vec3::Zero();           // p, q, r body rates
  std::vector<CanopySnapshot> canopies;
  std::vector<RiserSnapshot> risers;
  std::vector<std::string> contact_zones;  // zones of the capsule a riser has pressed on so far (loaded contact)
};

}  // namespace chutesim
