// U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), lower 86 km.
// Geometric altitude Z -> geopotential altitude H (eq. 18), then the seven linear-temperature layers of
// Table 4 with their published base temperatures, lapse rates and base pressures; pressure from the
// hydrostatic equation integrated per layer (eqs. 33a and 33b), density from the ideal gas law (eq. 42),
// speed of sound from eq. 50.
//
// Simplification: between 80 and 86 km the standard's kinetic temperature is the molecular-scale
// temperature times M/M0 (Table 8, at most 0.04 % below 1 at 86 km). Here M/M0 = 1 throughout: the
// sandbox decelerates below 40 km, where the standard itself has M = M0 exactly.
#include "aero/atmosphere.h"

#include "core/number_format.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace chutesim {
namespace {

// Constants of NOAA-S/T 76-1562, Table 2 (SI; R* and M0 in the standard's kmol units).
constexpr double kG0 = 9.80665;             // m/s^2 (also m^2/(s^2 m') for geopotential metres)
constexpr double kRStar = 8314.32;          // J/(kmol K), gas constant as adopted by the standard
constexpr double kM0 = 28.9644;             // kg/kmol, sea-level mean molecular weight
constexpr double kGamma = 1.4;              // ratio of specific heats (eq. 50)
constexpr double kR0 = 6356766.0;           // m, effective Earth radius for geopotential (eq. 18)
constexpr double kRAir = kRStar / kM0;      // J/(kg K), specific gas constant of air
constexpr double kGmr = kG0 * kM0 / kRStar; // K/m, hydrostatic constant g0 M0 / R* (eqs. 33a, 33b)

constexpr double kMinAltitudeM = -5000.0;  // geometric, lower end of the standard's tables
constexpr double kMaxAltitudeM = 86000.0;  // geometric, top of the homogeneous (M = M0) region

// One layer of Table 4: base geopotential altitude, base molecular-scale temperature, lapse rate
// dT/dH, and base pressure (Table 4 and the pressures printed with it at each H_b).
struct Layer {
  double baseH_m;
  double baseT_K;
  double lapse_Kpm;
  double baseP_Pa;
};

constexpr std::array<Layer, 7> kLayers = {{
    {0.0, 288.15, -0.0065, 101325.0},
    {11000.0, 216.65, 0.0, 22632.06},
    {20000.0, 216.65, 0.0010, 5474.889},
    {32000.0, 228.65, 0.0028, 868.0187},
    {47000.0, 270.65, 0.0, 110.9063},
    {51000.0, 270.65, -0.0028, 66.93887},
    {71000.0, 214.65, -0.0020, 3.956420},
}};

// eq. 18: geopotential altitude H (m') of geometric altitude Z (m).
double geopotentialAltitude(double z_m) { return kR0 * z_m / (kR0 + z_m); }

}  // namespace

Atmosphere::Atmosphere(const AtmosphereSpec& spec) : m_spec(spec) {}

AirState Atmosphere::at(double geometric_altitude_m) const {
  const double z = std::clamp(geometric_altitude_m, kMinAltitudeM, kMaxAltitudeM);
  if (z != geometric_altitude_m) {
    m_out_of_range("atmosphere: altitude " + formatNumber(geometric_altitude_m) +
                   " m is outside the US 1976 model's -5 to 86 km; the nearest end is used (warned once)");
  }
  const double h = geopotentialAltitude(z);

  // The layer whose base is the highest at or below H; the first layer extends below sea level.
  std::size_t i = 0;
  while (i + 1 < kLayers.size() && h >= kLayers[i + 1].baseH_m) ++i;
  const Layer& layer = kLayers[i];

  const double dh = h - layer.baseH_m;
  const double standardT = layer.baseT_K + layer.lapse_Kpm * dh;  // eq. 23
  double pressure = 0.0;
  if (layer.lapse_Kpm != 0.0) {
    // eq. 33a: P = Pb [Tb / (Tb + L (H - Hb))]^(g0 M0 / (R* L))
    pressure = layer.baseP_Pa * std::pow(layer.baseT_K / standardT, kGmr / layer.lapse_Kpm);
  } else {
    // eq. 33b: P = Pb exp(-g0 M0 (H - Hb) / (R* Tb))
    pressure = layer.baseP_Pa * std::exp(-kGmr * dh / layer.baseT_K);
  }

  // Hot/cold day: the temperature moves, the pressure keeps the standard profile, and density and
  // speed of sound follow the moved temperature; the density dispersion scales the result.
  AirState air;
  air.temperature_K = standardT + m_spec.temperature_offset_K;
  air.pressure_Pa = pressure;
  air.density_kgpm3 = m_spec.density_scale * pressure / (kRAir * air.temperature_K);  // eq. 42
  air.speed_of_sound_mps = std::sqrt(kGamma * kRAir * air.temperature_K);           // eq. 50
  return air;
}

}  // namespace chutesim
