#pragma once
// Units at the edge, SI inside (DESIGN.md convention 3). One table converts every unit a scene
// may name into SI; a quantity is checked against the dimension it must have.
#include <optional>
#include <string>
#include <string_view>

namespace chutesim {

enum class Dimension {
  kNone,          // dimensionless (ratios, coefficients, counts)
  kLength,        // m
  kMass,          // kg
  kTime,          // s
  kForce,         // N
  kPressure,      // Pa
  kAngle,         // rad
  kArea,          // m^2
  kVolume,        // m^3
  kVelocity,      // m/s
  kAcceleration,  // m/s^2
  kAngularRate,   // rad/s
  kInertia,       // kg m^2
  kStiffness,     // N/m
  kDamping,       // N s/m
  kDensity,       // kg/m^3
  kLinearDensity, // kg/m (mass per unit length: a riser)
  kTemperature,   // K (differences: a temperature offset)
  kFrequency,     // Hz
};

// Human name of a dimension, e.g. "length".
std::string_view dimensionName(Dimension d);
// The SI unit symbol of a dimension, e.g. "m", used in messages and docs.
std::string_view siUnit(Dimension d);

// A unit symbol as a column name spells it, the project's convention ("m/s" -> "mps", "deg/s" ->
// "dps", "m^2" -> "m2", "kg*m^2" -> "kgm2", "N/m" -> "Npm", "1/s" -> "Hz"); "" for "1" (no unit).
std::string columnUnit(std::string_view symbol);

struct UnitInfo {
  Dimension dimension;
  double toSi;  // SI value = value * toSi
};

// Looks a unit symbol up ("ft", "lbf", "psf", "deg", "ft^2", "slug*ft^2", ...). Empty optional when
// unknown. The empty string is the SI unit of whatever dimension is asked for (see toSi()).
std::optional<UnitInfo> lookupUnit(std::string_view symbol);

// Every unit symbol known, comma separated, for error messages and the scene README.
std::string knownUnits(Dimension d);

}  // namespace chutesim
