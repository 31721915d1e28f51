#pragma once
// Mean wind: a profile of speed and direction against altitude, linear between points.
#include <vector>

#include "core/source_loc.h"
#include "core/vec.h"

namespace chutesim {

struct WindPoint {
  double altitude_m = 0.0;
  double speed_mps = 0.0;
  double direction_from_rad = 0.0;  // meteorological: where the wind blows from, clockwise from north
};

struct WindSpec {
  std::vector<WindPoint> profile;     // sorted by altitude; empty = calm
  double speed_scale = 1.0;           // multiplies every profile speed (dispersion)
  double direction_offset_rad = 0.0;  // added to every direction (dispersion)
  double shear_per_s = 0.0;           // extra d|V|/dz in 1/s, above the lowest profile point
  SourceLoc loc;
};

class WindProfile {
 public:
  explicit WindProfile(const WindSpec& spec = {});
  // Velocity of the air (not the direction it comes from) in world ENU axes, m/s. Below the lowest
  // point and above the highest the end values hold (plus shear above the lowest).
  Vec3 at(double altitude_m) const;

 private:
  WindSpec m_spec;
};

}  // namespace chutesim
