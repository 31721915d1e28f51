#include "core/units.h"

#include <array>

#include "chutesim/math_constants.h"

namespace chutesim {
namespace {

struct UnitRow {
  std::string_view symbol;
  Dimension dimension;
  double toSi;
};

// Conversion factors are exact by definition (NIST SP 811, appendix B) except where noted.
constexpr double kFt = 0.3048;
constexpr double kLbm = 0.45359237;
constexpr double kLbf = 4.4482216152605;
constexpr double kSlug = kLbf / kFt;  // lbf s^2 / ft
constexpr double kDeg = kPi / 180.0;

constexpr std::array kUnits = {
    UnitRow{"1", Dimension::kNone, 1.0},
    UnitRow{"%", Dimension::kNone, 0.01},
    UnitRow{"m", Dimension::kLength, 1.0},
    UnitRow{"km", Dimension::kLength, 1000.0},
    UnitRow{"cm", Dimension::kLength, 0.01},
    UnitRow{"mm", Dimension::kLength, 0.001},
    UnitRow{"ft", Dimension::kLength, kFt},
    UnitRow{"in", Dimension::kLength, 0.0254},
    UnitRow{"nmi", Dimension::kLength, 1852.0},
    UnitRow{"kg", Dimension::kMass, 1.0},
    UnitRow{"g", Dimension::kMass, 0.001},
    UnitRow{"lb", Dimension::kMass, kLbm},
    UnitRow{"lbm", Dimension::kMass, kLbm},
    UnitRow{"slug", Dimension::kMass, kSlug},
    UnitRow{"s", Dimension::kTime, 1.0},
    UnitRow{"ms", Dimension::kTime, 0.001},
    UnitRow{"min", Dimension::kTime, 60.0},
    UnitRow{"N", Dimension::kForce, 1.0},
    UnitRow{"kN", Dimension::kForce, 1000.0},
    UnitRow{"lbf", Dimension::kForce, kLbf},
    UnitRow{"Pa", Dimension::kPressure, 1.0},
    UnitRow{"kPa", Dimension::kPressure, 1000.0},
    UnitRow{"psf", Dimension::kPressure, kLbf / (kFt * kFt)},
    UnitRow{"psi", Dimension::kPressure, kLbf / (0.0254 * 0.0254)},
    UnitRow{"rad", Dimension::kAngle, 1.0},
    UnitRow{"deg", Dimension::kAngle, kDeg},
    UnitRow{"m^2", Dimension::kArea, 1.0},
    UnitRow{"m2", Dimension::kArea, 1.0},
    UnitRow{"ft^2", Dimension::kArea, kFt * kFt},
    UnitRow{"ft2", Dimension::kArea, kFt * kFt},
    UnitRow{"m^3", Dimension::kVolume, 1.0},
    UnitRow{"ft^3", Dimension::kVolume, kFt * kFt * kFt},
    UnitRow{"m/s", Dimension::kVelocity, 1.0},
    UnitRow{"km/h", Dimension::kVelocity, 1000.0 / 3600.0},
    UnitRow{"ft/s", Dimension::kVelocity, kFt},
    UnitRow{"kt", Dimension::kVelocity, 1852.0 / 3600.0},
    UnitRow{"m/s^2", Dimension::kAcceleration, 1.0},
    UnitRow{"ft/s^2", Dimension::kAcceleration, kFt},
    UnitRow{"g0", Dimension::kAcceleration, 9.80665},
    UnitRow{"rad/s", Dimension::kAngularRate, 1.0},
    UnitRow{"deg/s", Dimension::kAngularRate, kDeg},
    UnitRow{"rpm", Dimension::kAngularRate, 2.0 * kPi / 60.0},
    UnitRow{"kg*m^2", Dimension::kInertia, 1.0},
    UnitRow{"slug*ft^2", Dimension::kInertia, kSlug * kFt * kFt},
    UnitRow{"N/m", Dimension::kStiffness, 1.0},
    UnitRow{"kN/m", Dimension::kStiffness, 1000.0},
    UnitRow{"lbf/ft", Dimension::kStiffness, kLbf / kFt},
    UnitRow{"lbf/in", Dimension::kStiffness, kLbf / 0.0254},
    UnitRow{"N*s/m", Dimension::kDamping, 1.0},
    UnitRow{"lbf*s/ft", Dimension::kDamping, kLbf / kFt},
    UnitRow{"kg/m^3", Dimension::kDensity, 1.0},
    UnitRow{"slug/ft^3", Dimension::kDensity, kSlug / (kFt * kFt * kFt)},
    UnitRow{"kg/m", Dimension::kLinearDensity, 1.0},
    UnitRow{"lb/ft", Dimension::kLinearDensity, kLbm / kFt},
    UnitRow{"K", Dimension::kTemperature, 1.0},
    UnitRow{"degC", Dimension::kTemperature, 1.0},  // offsets only: a difference of 1 degC is 1 K
    UnitRow{"degF", Dimension::kTemperature, 5.0 / 9.0},  // likewise, a difference
    UnitRow{"Hz", Dimension::kFrequency, 1.0},
    UnitRow{"1/s", Dimension::kFrequency, 1.0},  // rates of change per second, e.g. wind shear (m/s)/m
};

}  // namespace

std::string_view dimensionName(Dimension d) {
  switch (d) {
    case Dimension::kNone: return "dimensionless";
    case Dimension::kLength: return "length";
    case Dimension::kMass: return "mass";
    case Dimension::kTime: return "time";
    case Dimension::kForce: return "force";
    case Dimension::kPressure: return "pressure";
    case Dimension::kAngle: return "angle";
    case Dimension::kArea: return "area";
    case Dimension::kVolume: return "volume";
    case Dimension::kVelocity: return "velocity";
    case Dimension::kAcceleration: return "acceleration";
    case Dimension::kAngularRate: return "angular rate";
    case Dimension::kInertia: return "moment of inertia";
    case Dimension::kStiffness: return "stiffness";
    case Dimension::kDamping: return "damping";
    case Dimension::kDensity: return "density";
    case Dimension::kLinearDensity: return "linear density";
    case Dimension::kTemperature: return "temperature difference";
    case Dimension::kFrequency: return "frequency";
  }
  return "?";
}

std::string_view siUnit(Dimension d) {
  switch (d) {
    case Dimension::kNone: return "1";
    case Dimension::kLength: return "m";
    case Dimension::kMass: return "kg";
    case Dimension::kTime: return "s";
    case Dimension::kForce: return "N";
    case Dimension::kPressure: return "Pa";
    case Dimension::kAngle: return "rad";
    case Dimension::kArea: return "m^2";
    case Dimension::kVolume: return "m^3";
    case Dimension::kVelocity: return "m/s";
    case Dimension::kAcceleration: return "m/s^2";
    case Dimension::kAngularRate: return "rad/s";
    case Dimension::kInertia: return "kg*m^2";
    case Dimension::kStiffness: return "N/m";
    case Dimension::kDamping: return "N*s/m";
    case Dimension::kDensity: return "kg/m^3";
    case Dimension::kLinearDensity: return "kg/m";
    case Dimension::kTemperature: return "K";
    case Dimension::kFrequency: return "Hz";
  }
  return "?";
}

std::string columnUnit(std::string_view symbol) {
  if (symbol == "1" || symbol.empty()) return "";
  if (symbol == "1/s") return "Hz";
  if (symbol == "deg/s") return "dps";
  std::string out;
  for (const char c : symbol) {
    if (c == '/') out += "p";            // per: m/s -> mps, kg/m^3 -> kgpm3
    else if (c != '^' && c != '*') out += c;  // m^2 -> m2, kg*m^2 -> kgm2, N*s/m -> Nspm
  }
  return out;
}

std::optional<UnitInfo> lookupUnit(std::string_view symbol) {
  for (const auto& row : kUnits) {
    if (row.symbol == symbol) return UnitInfo{row.dimension, row.toSi};
  }
  return std::nullopt;
}

std::string knownUnits(Dimension d) {
  std::string out;
  for (const auto& row : kUnits) {
    if (row.dimension != d) continue;
    if (!out.empty()) out += ", ";
    out += row.symbol;
  }
  return out;
}

}  // namespace chutesim
