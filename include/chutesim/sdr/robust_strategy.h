#pragma once
// REQ-ROB: the robust release strategy, beyond the paper (issue 15). The predictor (III.C) releases
// at the predicted minimum of the energy metric (eq. 31), a proxy, with a model that has no
// dynamic aero. This strategy scores what matters, the motion after release: for each candidate
// release-command time in what is left of the window it propagates the ride under the drogues to
// that time (plus the latency), then the free flight after release (no drogue term) over a horizon
// of about one free-flight half period, and takes the smallest total angle of attack reached
// there (eq. 32). The best candidate is the one whose minimum is largest; release when it is now.
// Both phases fly the flight software's nominal Cmq(alpha_total) table (the dynamic damping the
// predictor's model leaves out). The best candidate is always one that can still be commanded, so
// the release never slides out of the window.
#include "chutesim/sdr/simplified_dynamics.h"
#include "chutesim/sdr/strategy.h"

namespace chutesim::sdr {

struct RobustParams {
  VehicleModel vehicle;          // under the drogues, with cmq_alpha_total filled
  double latency_s = 0.070;      // command to cutters
  double ride_step_s = 0.15;     // RK4 step of the ride under the drogues (states between steps interpolated)
  double candidate_spacing_s = 0.1;  // between candidate release-command times
  double free_flight_s = 2.9;    // horizon of the free flight scored after each candidate release
  double free_step_s = 0.3;      // longest RK4 step of the free flight (equal steps that end at the horizon)
  int max_candidates = 64;       // bound on candidates per frame (the window up to 6.3 s at 0.1 s); <= kMaxCandidates
  double period_s = 0.025;       // frame period: a best candidate less than half a frame ahead is now
};

struct RobustPrediction {
  double t_best_s = -1;          // command time of the best candidate, from now
  double score_now_deg = -1;     // min total AoA after a release commanded now
  double score_best_deg = -1;    // and after the best candidate
  int candidates = 0;
  int steps = 0;                 // RK4 steps of the ride and of every free flight
};

// Candidates per frame at most, whatever max_candidates says (their release states are kept in a
// fixed array: no allocation).
constexpr int kMaxCandidates = 128;

// One frame's search over the candidates from `start` (the navigated state now) with
// `window_left_s` of the window left. `hint_s` (the command time, from now, of a candidate likely
// to be best; negative: none) only orders the search: the result is the same with any hint.
RobustPrediction predictRobust(const RobustParams& p, const VehicleModel& free_flight, const RotState& start,
                               double qbar_Pa, double vinf_mps, double window_left_s, double hint_s = -1.0);

class RobustStrategy final : public Strategy {
 public:
  explicit RobustStrategy(const RobustParams& p);
  const char* name() const override { return "robust"; }
  void reset() override { m_last_best_s = -1.0; }
  Decision step(const NavState& nav) override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<RobustStrategy>(*this); }
  const RobustParams& params() const { return m_params; }

 private:
  RobustParams m_params;
  VehicleModel m_free_flight;  // the same vehicle without the drogues
  double m_last_best_s = -1.0;  // the last frame's best candidate, from then (the search's hint)
};

}  // namespace chutesim::sdr
