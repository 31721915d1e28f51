#include "sim/fault_check.h"

#include <cmath>

#include "physics/physics_world.h"

namespace chutesim {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

std::optional<BodyFault> firstBodyFault(const PhysicsWorld& world) {
  for (int b = 0; b < world.bodyCount(); ++b) {
    const BodyMotion st = world.motion(b);
    if (!finite(st.position_m) || !finite(st.velocity_mps) || !finite(st.omega_world_radps)) {
      return BodyFault{b, "state is not finite"};
    }
    if (st.velocity_mps.norm() > kFaultSpeed_mps) return BodyFault{b, "speed above 5000 m/s"};
    if (st.omega_world_radps.norm() > kFaultRate_radps) return BodyFault{b, "angular rate above 500 rad/s"};
    if (st.position_m.z() < kFaultAltitude_m) return BodyFault{b, "altitude below -10 km"};
  }
  return std::nullopt;
}

}  // namespace chutesim
