#pragma once
// REQ-PRED: the numeric predictor (paper III.C). Each frame: integrate the simplified dynamics
// forward by the release latency (the physical release state of a release now, t_go = 0), then march
// to the end of the window computing the energy metric (eq. 31, sign of eq. 30) at every step; the
// time of the minimum is the time to go. Release when the time to go is zero.
//
// REQ-PRED-11: the energy is computed at every `step_s` (the release opportunities), but the march
// takes its RK4 steps every `march_step_s`, a whole number of `step_s`, and reads the states between
// by cubic Hermite interpolation of the steps' states and derivatives (ride_march.h; the derivative
// at a step is the first stage of the next, so the reading costs no evaluation of the model). With
// march_step_s = step_s the march is the paper's, an RK4 step per energy.
#include "chutesim/sdr/energy_metric.h"
#include "chutesim/sdr/simplified_dynamics.h"
#include "chutesim/sdr/strategy.h"

namespace chutesim::sdr {

struct PredictorParams {
  VehicleModel vehicle;
  EnergyParams energy;
  double latency_s = 0.070;   // command to cutters (plus any computation time)
  double step_s = 0.025;      // energy grid: one 40 Hz frame, the resolution of the release opportunities
  double march_step_s = 0.1;  // RK4 step of the march, rounded down to a whole number of step_s (>= 1)
  int max_steps = 2000;       // bound on the march per frame (window up to max_steps * step_s)
  double period_s = 0.025;    // frame period: a minimum less than half a frame ahead counts as now
};

struct Prediction {
  double t_go_s = -1;          // time from now of the minimum energy (multiple of step_s)
  double energy_now_J = -1;    // at the physical release state of a release now
  double energy_min_J = -1;
  int steps = 0;               // RK4 steps: the latency integration and the march's
  bool hit_limit = false;      // max_steps stopped the latency integration or the march before the
                               // window end, or step_s was not a positive finite number
};

// One prediction from a state, over `window_left_s`; optionally the trajectory (t, state, energy)
// through a callback that must not allocate in flight use (a tool may).
struct PredictedPoint {
  double t_s;
  RotState state;
  double energy_J;
};
using PredictionSink = void (*)(void* context, const PredictedPoint& point);
Prediction predict(const PredictorParams& p, const RotState& start, double qbar_Pa, double vinf_mps,
                   double window_left_s, PredictionSink sink = nullptr, void* context = nullptr);

class PredictorStrategy final : public Strategy {
 public:
  explicit PredictorStrategy(const PredictorParams& p) : m_params(p) {}
  const char* name() const override { return "predictor"; }
  void reset() override {}
  Decision step(const NavState& nav) override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<PredictorStrategy>(*this); }
  const PredictorParams& params() const { return m_params; }

 private:
  PredictorParams m_params;
};

}  // namespace chutesim::sdr
