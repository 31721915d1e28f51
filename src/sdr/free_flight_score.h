#pragma once
// REQ-ROB-5: the robust strategy's score of one candidate release, the smallest total angle of
// attack (eq. 32) the free flight after it reaches (the drogues gone) over a horizon of about one
// free-flight half period. Flight-software rules: no allocation, no exceptions, bounded loops.
#include "chutesim/sdr/simplified_dynamics.h"

namespace chutesim::sdr {

// Total angle of attack, degrees: acos(cos alpha cos beta) for the freestream of eq. 9.
double alphaTotalDeg(const RotState& s);

// The free flight from `release_state` under `free_flight` (a model without the drogue term),
// integrated by RK4 in equal steps of at most `max_step_s` that end at `horizon_s`. The minimum is
// that of the cubic Hermite interpolant of the total angle of attack through the steps' values and
// rates (the rates come from the model's derivative at each step, the first stage of the next
// step: no extra evaluation), so a minimum between steps is found to the interpolant's fourth
// order. `steps` (optional) counts the steps. With `give_up_at_deg`, the integration stops as
// soon as the minimum is at or below it (a candidate that can no longer beat the best so far) and
// returns that value.
double freeFlightMinAlphaTotalDeg(const VehicleModel& free_flight, const RotState& release_state, double qbar_Pa,
                                  double vinf_mps, double horizon_s, double max_step_s, int* steps = nullptr,
                                  double give_up_at_deg = -1.0);

}  // namespace chutesim::sdr
