#pragma once
// U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), geometric altitude in, air state out.
#include <string>

#include "core/log.h"
#include "core/source_loc.h"

namespace chutesim {

struct AtmosphereSpec {
  std::string model = "us1976";       // the only model so far
  double temperature_offset_K = 0.0;  // added to the standard temperature (hot or cold day)
  double density_scale = 1.0;         // multiplies the density (dispersion)
  SourceLoc loc;
};

struct AirState {
  double temperature_K = 0.0;
  double pressure_Pa = 0.0;
  double density_kgpm3 = 0.0;
  double speed_of_sound_mps = 0.0;
};

class Atmosphere {
 public:
  explicit Atmosphere(const AtmosphereSpec& spec = {});
  // Valid from -5 km to 86 km geometric altitude; outside that the nearest end is used.
  AirState at(double geometric_altitude_m) const;

 private:
  AtmosphereSpec m_spec;
  WarnOnce m_out_of_range;
};

}  // namespace chutesim
