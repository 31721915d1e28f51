#pragma once
// The numerical fault check after every physics step (MuJoCo's mj_checkPos idea): every body's
// state must be finite and nothing absurd. A fault ends the case as numeric_fault with a
// diagnostic naming what, when and which body (docs/hardening.md).
#include <optional>

namespace chutesim {

class PhysicsWorld;

// Limits past which a state is taken for a blown-up integration, not flight.
constexpr double kFaultSpeed_mps = 5000.0;
constexpr double kFaultRate_radps = 500.0;
constexpr double kFaultAltitude_m = -10000.0;

struct BodyFault {
  int body = -1;
  const char* what = "";  // e.g. "speed above 5000 m/s"
};

// The first body, in handle order, whose state is at fault; none when all are sound.
std::optional<BodyFault> firstBodyFault(const PhysicsWorld& world);

}  // namespace chutesim
