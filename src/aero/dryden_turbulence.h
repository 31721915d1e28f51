#pragma once
// Dryden turbulence (MIL-F-8785C, section 3.7.2; MIL-HDBK-1797), as gust velocities added to the
// air velocity of every body. The shaping filters are driven by a deterministic normal stream, so a
// seed gives the same gusts on any machine.
#include <cstdint>

#include "core/source_loc.h"
#include "core/vec.h"

namespace chutesim {

enum class TurbulenceIntensity { kNone, kLight, kModerate, kSevere };

struct TurbulenceSpec {
  TurbulenceIntensity intensity = TurbulenceIntensity::kNone;
  double sigma_mps = -1.0;        // > 0 overrides the intensity's sigma
  double length_scale_m = 533.4;  // L_u = L_v = L_w: 1750 ft, the medium/high-altitude scale
  SourceLoc loc;
};

class DrydenTurbulence {
 public:
  DrydenTurbulence(const TurbulenceSpec& spec, std::uint64_t seed);
  // Advances the shaping filters by dt for a vehicle flying at airspeed V, and returns the gust
  // velocity in world ENU axes (m/s). The longitudinal axis is taken as vertical, as a parachute
  // descent is; the two lateral components are horizontal.
  Vec3 step(double dt_s, double airspeed_mps);
  Vec3 current() const { return m_gust; }
  double sigma_mps() const { return m_sigma; }

 private:
  double m_sigma = 0.0;
  double m_length = 533.4;
  Vec3 m_gust = Vec3::Zero();
  Vec3 m_state2 = Vec3::Zero();  // second filter state for the lateral (second-order) filters
  std::uint64_t m_rng = 0;
  double normal();               // standard normal from the deterministic stream
  bool m_has_spare = false;
  double m_spare = 0.0;
};

}  // namespace chutesim
