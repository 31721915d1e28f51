#pragma once
// Plain descriptions of what the physics world holds. No Bullet type appears here: the physics
// module is the only code that sees Bullet (DESIGN.md module table).
#include <array>
#include <vector>

#include "core/bridle.h"
#include "core/vec.h"

namespace chutesim {

// A rigid body. The body frame origin is the centre of mass; inertia is about it in body axes.
struct BodyDesc {
  double mass_kg = 1.0;                        // 0 makes a fixed body (a test anchor)
  Mat3 inertia_kgm2 = Mat3::Identity();
  Vec3 position_m = Vec3::Zero();              // world
  Quat orientation = Quat::Identity();         // body -> world
  Vec3 velocity_mps = Vec3::Zero();            // world
  Vec3 omega_body_radps = Vec3::Zero();        // body axes
};

// Where a body is and how it moves, without its attitude (cheaper: no rotation matrix to quaternion).
struct BodyMotion {
  Vec3 position_m = Vec3::Zero();       // centre of mass, world
  Vec3 velocity_mps = Vec3::Zero();     // world
  Vec3 omega_world_radps = Vec3::Zero();
};

struct BodyState {
  Vec3 position_m = Vec3::Zero();
  Quat orientation = Quat::Identity();         // body -> world
  Vec3 velocity_mps = Vec3::Zero();            // world
  Vec3 omega_world_radps = Vec3::Zero();
  double mass_kg = 0.0;
  Vec3 omega_body() const { return orientation.conjugate() * omega_world_radps; }
  // World position and velocity of a point fixed in the body (body axes, from the CG).
  Vec3 pointPosition(const Vec3& r_body) const { return position_m + orientation * r_body; }
  Vec3 pointVelocity(const Vec3& r_body) const {
    return velocity_mps + omega_world_radps.cross(orientation * r_body);
  }
};

// A soft, tension-only elastic riser between two body-fixed points: T = k e + c de/dt when the
// stretch e = |pB - pA| - L0 would be positive at the end of the step, else slack (T = 0).
struct RiserParams {
  double length_m = 1.0;
  double stiffness_Npm = 1.0;
  double damping_Nspm = 0.0;
  // Twist: a riser of several legs or lines resists relative rotation of its ends about its axis
  // like a multifilar pendulum, with torsional stiffness k_t = T r^2 / L (T the tension, r the
  // spread of the legs, L their length). twist_arm_m is the effective r^2 / L of the whole riser;
  // 0 makes the riser a free swivel.
  double twist_arm_m = 0.0;
};

// A riser as a line of `segments` equal segments (issue 7: riser contact), in place of the two-point
// riser: the same whole-riser length, stiffness and damping (each segment has N times the stiffness
// and damping over 1/N of the length, so both forms give the same steady tension and stretch), with
// the riser's mass lumped at the inner nodes, cross-flow drag on them, and contact with friction
// against the world's contact shapes (physics/riser_line.h has the solve).
struct RiserLineParams {
  RiserParams riser;
  int segments = 20;
  double mass_per_length_kgpm = 0.1;
  double thickness_m = 0.04;          // webbing thickness; half of it is the contact offset from a surface
  double friction = 0.3;              // Coulomb coefficient against every contact shape
  double drag_width_m = 0.05;         // cross-flow drag width (webbing width), 0 for none
  double drag_coefficient = 1.2;      // cross-flow drag coefficient on that width
  // Stowed: the line starts packed in a bag at end B and pays out, node by node, as B moves away
  // (a deployment); else it starts straight between its ends.
  bool stowed = false;
};

// Where one node of a riser line touches a contact shape over the last step.
struct NodeContact {
  int node = 0;                 // 1 .. segments-1 (the inner nodes)
  int body = -1;                // the shape's body
  int zone = -1;                // the shape's zone index
  Vec3 point_shape_m = Vec3::Zero();  // contact point, shape frame (for the capsule: structural frame)
  Vec3 point_world_m = Vec3::Zero();
  double normal_N = 0.0;        // normal force over the step
  double friction_N = 0.0;      // friction force magnitude
  double slip_mps = 0.0;        // sliding speed of the node over the surface
};

// What a riser line's steps have cost, counted (the benchmark's per-node figures, issue 19): its
// steps, the linear solves they took (a step re-solves while the taut set, the pushing contacts or
// the linearisation move), and the rows of those solves.
struct LineWork {
  long long steps = 0;
  long long solves = 0;
  long long rows_solved = 0;
  LineWork& operator+=(const LineWork& o) {
    steps += o.steps;
    solves += o.solves;
    rows_solved += o.rows_solved;
    return *this;
  }
};

// The line's shape and contacts after the last step.
struct RiserLineState {
  std::vector<Vec3> points_m;          // end A, the inner nodes, end B (world)
  std::vector<double> tension_N;       // per segment
  std::vector<NodeContact> contacts;   // touching nodes, in node order
  int stowed_nodes = 0;                // inner nodes still in the bag
};

struct RiserState {
  double tension_N = 0.0;  // applied over the last step (the impulse divided by the step)
  double step_peak_N = 0.0;  // the largest over the last step's substeps (a snatch is flown in substeps)
  double length_m = 0.0;   // current distance between the attach points
  bool taut = false;
  double twist_rad = 0.0;        // accumulated relative rotation of end B about the axis
  double twist_torque_Nm = 0.0;  // restoring torque over the last step
  Vec3 end_a_m = Vec3::Zero();  // world positions of the two ends (end A: a bridle's confluence)
  Vec3 end_b_m = Vec3::Zero();
  // A bridled riser (PhysicsWorld::setBridle): each leg's tension per unit riser tension, in leg
  // order, at the confluence's last place (0 on a slack leg).
  int legs = 0;
  std::array<double, kMaxBridleLegs> leg_share{};
};

}  // namespace chutesim
