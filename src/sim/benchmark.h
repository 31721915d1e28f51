#pragma once
// Speed of the truth model, measured (never asserted in a test): cost per step of the full world,
// the real-time factor of one case, and the ratio to a bare Bullet world with the same bodies.
#include <string>

#include "physics/body_types.h"
#include "sim/model.h"
#include "sim/step_profile.h"

namespace chutesim {

struct BenchReport {
  long long steps = 0;
  double sim_time_s = 0;
  double wall_s = 0;
  double us_per_step = 0;        // full executive: sequence, aero, risers, Bullet, checks
  double real_time_factor = 0;   // simulated seconds per wall second
  int bodies = 0;
  int risers = 0;
  LineWork lines;                // what the riser lines cost over one flight (counts)
  double bare_us_per_step = 0;   // Bullet alone: the same bodies, no forces, no risers
  double ratio_to_bare = 0;
  // With `stages`: one more flight with the stages of each step timed (sim/step_profile.h), and the
  // cost of one clock reading, which perStep() takes off: the breakdown of the full world's step.
  StepProfile profile;
  double lap_cost_s = 0;
  double profiled_us_per_step = 0;  // that flight's whole step, readings included
};

// Flies the scene `repeats` times (best of) and steps the bare world as many steps; with
// `stages`, one more flight timed stage by stage (BenchReport::profile).
BenchReport benchmarkScene(const Model& model, int repeats, bool stages = false);

// Cost of a riser line's block elimination alone (physics/block_tridiagonal.h), ns per row: a
// system of `rows` rows shaped as a taut line's (mass plus segment blocks on the diagonal, the
// segments' blocks off it), solved over and over, best of three rounds. The floor of a line's
// solve, with no assembly, linearisation or contact around it.
double benchmarkBlockSolve_ns_per_row(int rows);

// Cost of one call of a strategy that predicts (paper IV.D: the predictor; the robust strategy),
// fed the navigated states of a recorded drogue ride through the window: at the window's start
// (the whole window left) and across it.
struct StrategyCallBench {
  int calls = 0;
  double start_us = 0;         // median of the calls with the whole window left
  double median_us = 0;        // across the window
  double worst_us = 0;
  double frame_fraction = 0;   // worst / the frame period
  double period_s = 0.025;
  int worst_steps = 0;         // RK4 steps of the model in the worst call
  int max_steps = 0;           // and the most in any call
  double ns_per_step = 0;      // median over the calls of the cost of one RK4 step
  // The predictor only: its time to go against the paper's march (an RK4 step per energy,
  // march_step_s = step_s) from the same states. REQ-PRED-11.
  int tgo_equal = 0;            // calls whose time to go is the same
  int tgo_max_diff_steps = 0;   // the largest difference, in energy steps
  int release_differs = 0;      // calls where one releases now (t_go = 0) and the other does not
};
StrategyCallBench benchmarkStrategyCalls(const Model& model, const std::string& strategy);

}  // namespace chutesim
