#pragma once
// REQ-ROB-4: the ride under the drogues, marched once per frame for every candidate release of the
// robust strategy. The ride is autonomous (constant q and V, section II.C), so the states at any
// times ahead come from one march. The march takes RK4 steps of `step_s` (the nodes) and gives
// the state at a time between two nodes by cubic Hermite interpolation of the nodes' states and
// derivatives (the derivative at a node is the first stage of the step from it, so the dense
// output costs no extra evaluation of the model). Flight-software rules: no allocation, bounded.
#include "chutesim/sdr/simplified_dynamics.h"
#include "sdr/integration_steps.h"

namespace chutesim::sdr {

class RideMarch {
 public:
  // The march from `start` (t = 0) with nodes every `step_s` seconds. `steps` counts the RK4 steps.
  // At most `max_nodes` nodes are taken.
  RideMarch(const VehicleModel& m, const RotState& start, double qbar_Pa, double vinf_mps, double step_s, int* steps,
            int max_nodes = kMaxIntegrationSteps);
  // The state at `t_s` >= the last time asked for (the march only goes forward). Past the last
  // node allowed, the last node's state is returned.
  RotState at(double t_s);

 private:
  struct Node {
    RotState y;
    RotState f;  // dy/dt at y
    double t = 0;
  };
  void advance();

  const VehicleModel& m_model;
  double m_qbar, m_v, m_h;
  int* m_steps;
  int m_nodes = 0, m_max_nodes;
  Node m_a, m_b;  // the nodes on either side of the last time asked for
};

}  // namespace chutesim::sdr
