#pragma once
// A riser as a line of segments that touches contact shapes (issue 7: riser contact). Bullet-free:
// the physics world hands it its two ends and the placed shapes each step, and applies the forces it
// returns to the bodies.
//
// The step is backward Euler on the whole line at once (Baraff and Witkin, "Large steps in cloth
// simulation", SIGGRAPH 1998: implicit springs). The unknowns are the end-of-step velocities v' of
// every point: the two attach points (through each body's point inverse mass W, so the line feels
// the capsule's and the canopy's inertia) and the inner nodes (mass m = rho L0/N each). Segment j,
// between points j and j+1, of length l now and l' = |d + h (v'_{j+1} - v'_j)| at the end of the
// step, pulls with T(l') = k (l' - L0/N) + c (l' - l)/h: the spring on the end-of-step stretch, the
// damper on the length gained over the step (so the stretch a turning segment gains is damped as
// well). Its force T n' is linearised about the last solve's end-of-step chord (linearise():
// Newton's method, re-solved until the linear forces are the exact ones to kLinearisationStrain),
// with the geometric stiffness (T / l)(I - n n^T) that makes the taut line's sideways waves implicit
// too. About the start of the step this is k e n + (h K + c n n^T)(v'_{j+1} - v'_j). Every point
// couples only to its neighbours, so the system is block tridiagonal and is solved in O(N)
// (engine-notes.md: per-segment explicit springs blew up at 5 ms).
//
// Tension only: a segment pulls only if it is stretched at the end of the step (to within
// kTautMargin of its length) and its tension there is positive (its damper never pulls a slack
// segment, nor pushes); which segments are taut is found by re-solving until the set stops changing.
// While the line pays out, its end at the bag is pulled toward it by the momentum flux of the line
// the bag strips (payoutPull()). A step in which the ends reach the length, and the snatch after it,
// is flown in substeps (stepWanted(), snatch_timing.h).
//
// Contact: a node within reach of a shape this step (its signed distance minus the line's radius,
// phi, smaller than what it and the shape can close in a step plus a margin) gets a speculative
// contact: a stiff implicit normal spring on the end-of-step gap phi + h n.(v' - v_s), active only
// while it pushes (N > 0). Since the gap is that at the end of the step, a node cannot pass through
// a shell however fast it comes (no tunnelling). Friction is Coulomb, regularised below eps: an
// implicit tangential damper b = mu N / max(|v_t|, eps), its N and v_t re-estimated on each re-solve
// and carried between steps, so that sliding nodes feel mu N against their slip and stuck nodes
// creep slower than eps. Over a wrap, the tension then falls as T_out / T_in = exp(mu theta) (the
// capstan equation) as the segments shrink. The shape's body is taken as moving with its velocity
// over the step (a heavy capsule under light nodes); it receives the contact forces.
//
// Twist: as the two-point riser (riser_constraint.h), about the chord between the ends, with the
// mean of the end segments' tensions.
#include <vector>

#include "physics/block_tridiagonal.h"
#include "physics/body_types.h"
#include "physics/contact_shape.h"

namespace chutesim {

// One end of a line: a point fixed in a body, and what the body alone would do over the step.
struct LineEnd {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 acceleration_mps2 = Vec3::Zero();    // of the point, from the forces already applied
  Mat3 point_inverse_mass = Mat3::Zero();   // dv = W F for a force F at the point (0: a fixed body)
  Vec3 omega_radps = Vec3::Zero();
  Mat3 inverse_inertia = Mat3::Zero();      // world axes
};

// A contact shape on its body, placed for this step.
struct PlacedShape {
  const ContactShape* shape = nullptr;
  int body = -1;
  Vec3 origin_m = Vec3::Zero();       // the shape frame's origin, world
  Mat3 rotation = Mat3::Identity();   // shape frame -> world
  Vec3 cg_m = Vec3::Zero();           // the body's centre of mass and motion
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 omega_radps = Vec3::Zero();
  Vec3 acceleration_mps2 = Vec3::Zero();
  // The fastest any point of the shape moves by the body's turning, |omega| times the reach of the
  // shape from the CG (m/s): part of how far a node must be looked for.
  double turning_speed_mps = 0;
};

struct LineAir {
  double density_kgpm3 = 0.0;
  Vec3 wind_mps = Vec3::Zero();
};

// What the line does to the bodies over the step.
struct LineForces {
  Vec3 end_a_N = Vec3::Zero();  // on body A at its attach point, world
  Vec3 end_b_N = Vec3::Zero();
  Vec3 twist_axis = Vec3::UnitX();
  double twist_torque_Nm = 0;   // +axis on A, -axis on B
  struct OnShape {
    int body = -1;
    Vec3 point_m = Vec3::Zero();  // world
    Vec3 force_N = Vec3::Zero();
  };
  std::vector<OnShape> on_shapes;
};

class RiserLine {
 public:
  // A line between the ends' current world positions: straight between them, or all in the bag at
  // end B when stowed (inner nodes moving with B).
  RiserLine(const RiserLineParams& params, const LineEnd& a, const LineEnd& b);
  // A line laid along the given inner nodes (segments - 1 points, at rest), e.g. wrapped on a drum.
  RiserLine(const RiserLineParams& params, const LineEnd& a, const LineEnd& b, const std::vector<Vec3>& inner_m);

  const LineForces& step(double h, const LineEnd& a, const LineEnd& b, const std::vector<PlacedShape>& shapes,
                         const Vec3& gravity_mps2, const LineAir& air);
  // The substep this line asks for in a step of h with these ends (h itself when no snatch is
  // near; snatch_timing.h): changes nothing.
  double stepWanted(double h, const LineEnd& a, const LineEnd& b) const;

  // The two-point riser's view: the tension at end A, the path length, the ends.
  RiserState state() const;
  RiserLineState lineState() const;
  // The first point along the line from end A (node 1, in the bag while stowed), world.
  const Vec3& firstNode() const { return m_x[1]; }
  // The touching nodes after the last step (lineState().contacts without copying the line).
  const std::vector<NodeContact>& contacts() const { return m_touching; }
  const RiserLineParams& params() const { return m_params; }
  const LineWork& work() const { return m_work; }

 private:
  struct Contact {
    bool candidate = false, active = false;
    int body = -1;   // the shape's
    int zone = -1;
    Vec3 normal = Vec3::UnitX(), point_shape = Vec3::Zero(), point_world = Vec3::Zero();
    Vec3 surface_velocity = Vec3::Zero();
    double gap_m = 0;
    double normal_N = 0, friction_N = 0, slip_mps = 0;
    double damper_Nspm = 0;  // friction's b
  };
  struct Segment {
    bool exists = false, active = false;
    Vec3 start = Vec3::UnitX();  // the chord j -> j+1 at the start of the step (m)
    double start_length = 0;     // its length (m)
    // The linearisation point (linearise()): the chord's direction there, and the force on point
    // j as pull + a (v'_{j+1} - v'_j).
    Vec3 n = Vec3::UnitX();
    Vec3 pull = Vec3::Zero();
    Mat3 a = Mat3::Zero();    // h K
    double tension_N = 0;
  };

  int innerCount() const { return m_params.segments - 1; }
  int deployedCount() const { return innerCount() - m_stowed; }
  void payOut(const LineEnd& b);
  void payoutPull(const LineEnd& b);
  void findContacts(double h, const std::vector<PlacedShape>& shapes);
  void prepareNodes(double h, const Vec3& gravity, const LineAir& air);
  void assemble(double h, const LineEnd& a, const LineEnd& b);
  bool updateActiveSets(double h, bool may_leave);
  void linearise(Segment& s, double h, const Vec3& dv_lin) const;
  void relinearise(double h);
  double tensionAt(const Segment& s, double h, double end_length_m) const;
  bool taut(const Segment& s, double h, double end_length_m) const;
  bool linearisationHolds(double h) const;
  void twist(double h, const LineEnd& a, const LineEnd& b);
  void finish(double h);
  double pathLength() const;
  bool reachesLength(double h, const LineEnd& a, const LineEnd& b) const;
  bool paysOutLast(double h, const LineEnd& b) const;
  double snatchTimeConstant(const LineEnd& a, const LineEnd& b) const;

  RiserLineParams m_params;
  double m_radius_m = 0.0;  // half the thickness: a node touches a surface this far from it
  double m_segment_length;     // L0 / N
  double m_node_mass;          // rho L0 / N
  double m_k, m_c;             // per segment: N k and N c
  std::vector<Vec3> m_x, m_v;  // points 0 .. N (0 and N: the attach points at the start of the step)
  std::vector<Vec3> m_solution;
  std::vector<Segment> m_segments;
  std::vector<Contact> m_contacts;  // per point (only inner nodes touch)
  std::vector<Vec3> m_bound_centres_m;  // scratch: each shape's bounding sphere's centre, world
  // Scratch of a step: each inner node's row as far as it holds over the step (prepareNodes()), and
  // each segment's coupling -h K between its points' rows in the present solve.
  std::vector<Mat3> m_node_diag;
  std::vector<Vec3> m_node_rhs;
  std::vector<Mat3> m_coupling;
  std::vector<NodeContact> m_touching;  // the active ones after the step, in node order
  double m_length_m = 0;                // along the line out of the bag, then to the bag
  std::vector<double> m_prev_normal_N, m_prev_slip_mps;  // friction's estimates, carried between steps
  int m_stowed = 0;
  double m_twist_rad = 0;
  double m_snatch_left_s = 0;  // fine steps go on this much longer (s) after the ends reach the length
  Vec3 m_payout_pull_N = Vec3::Zero();  // on the last node out, toward the bag (payoutPull)
  double m_tau_s = 0;          // the axial time constant of that snatch
  BlockTridiagonal m_system;
  LineForces m_forces;
  LineWork m_work;
};

}  // namespace chutesim
