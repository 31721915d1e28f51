#pragma once
// The C interface's plain structs (chutesim/sdr.h) and the C++ types, one way each: a C++ program
// that reads frames into chutesim_sdr_nav (examples/sdr_embed) and the C interface itself convert
// through these.
#include "chutesim/sdr.h"
#include "chutesim/sdr/decision.h"
#include "chutesim/sdr/nav_state.h"

namespace chutesim::sdr {

NavState navState(const chutesim_sdr_nav& in);
chutesim_sdr_decision cDecision(const Decision& d);

}  // namespace chutesim::sdr
