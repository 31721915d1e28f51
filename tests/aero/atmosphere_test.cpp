// U.S. Standard Atmosphere 1976 against the values the standard publishes.
#include "aero/atmosphere.h"
#include "strict_test.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>

using namespace chutesim;

namespace {

// One row of NOAA-S/T 76-1562 Table I (geometric altitude, SI): T to 3 decimals, P and rho to
// 5 significant figures, speed of sound to 3 decimals.
struct TableRow {
  double z_m;
  double t_K;
  double p_Pa;
  double rho_kgpm3;
  double a_mps;
};

constexpr std::array<TableRow, 8> kTableI = {{
    {-5000.0, 320.676, 1.7776e5, 1.9311e0, 358.986},
    {0.0, 288.150, 1.01325e5, 1.2250e0, 340.294},
    {1000.0, 281.651, 8.9876e4, 1.1117e0, 336.435},
    {11000.0, 216.774, 2.2700e4, 3.6480e-1, 295.154},
    {20000.0, 216.650, 5.5293e3, 8.8910e-2, 295.070},
    {32000.0, 228.490, 8.8906e2, 1.3555e-2, 303.025},
    {50000.0, 270.650, 7.9779e1, 1.0269e-3, 329.799},
    {70000.0, 219.585, 5.2209e0, 8.2829e-5, 297.061},
}};

// eq. 18 inverted: the geometric altitude of a geopotential altitude, r0 = 6356766 m.
double geometricOf(double h_m) { return 6356766.0 * h_m / (6356766.0 - h_m); }

}  // namespace

TEST_CASE("atmosphere: US1976 Table I values at geometric altitudes") {
  const Atmosphere atm;
  for (const TableRow& row : kTableI) {
    CAPTURE(row.z_m);
    const AirState air = atm.at(row.z_m);
    // Table I rounds T and a to 0.001 and P, rho to 5 significant figures: allow half a unit in the
    // last printed digit (plus 1e-9 for the binary representation of the printed value).
    CHECK(std::abs(air.temperature_K - row.t_K) <= 0.0005 + 1e-9);
    CHECK(std::abs(air.speed_of_sound_mps - row.a_mps) <= 0.0005 + 1e-9);
    // Half a unit in the 5th significant figure, relative to the printed mantissa (>= 1).
    CHECK(std::abs(air.pressure_Pa / row.p_Pa - 1.0) <= 5e-5);
    CHECK(std::abs(air.density_kgpm3 / row.rho_kgpm3 - 1.0) <= 5e-5);
  }
}

TEST_CASE("atmosphere: standard-atmosphere ratios at 8000 ft and 25000 ft pressure altitude") {
  // The familiar ratio tables (theta = T/T0, delta = p/p0, sigma = rho/rho0) are in geopotential
  // (pressure) altitude; the geometric altitude is 0.9 m and 9.2 m higher. Ignoring the
  // geopotential conversion would move sigma at 25000 ft by 5e-4 and fail.
  struct RatioRow {
    double h_ft;
    double theta;
    double delta;
    double sigma;
  };
  const std::array<RatioRow, 2> rows = {
      {{8000.0, 0.9450, 0.7428, 0.7860}, {25000.0, 0.8281, 0.3711, 0.4481}}};
  const Atmosphere atm;
  for (const RatioRow& row : rows) {
    CAPTURE(row.h_ft);
    const AirState air = atm.at(geometricOf(row.h_ft * 0.3048));
    // Ratios printed to 4 decimals: half a unit in the last digit.
    CHECK(std::abs(air.temperature_K / 288.15 - row.theta) <= 5e-5);
    CHECK(std::abs(air.pressure_Pa / 101325.0 - row.delta) <= 5e-5);
    CHECK(std::abs(air.density_kgpm3 / 1.2250 - row.sigma) <= 5e-5);
  }
}

TEST_CASE("atmosphere: layer bases reproduce the published base temperatures and pressures") {
  // NOAA-S/T 76-1562 Table 4: geopotential base altitude, base temperature, base pressure (7 figures).
  struct Base {
    double h_m;
    double t_K;
    double p_Pa;
  };
  const std::array<Base, 6> bases = {{{11000.0, 216.65, 22632.06},
                                      {20000.0, 216.65, 5474.889},
                                      {32000.0, 228.65, 868.0187},
                                      {47000.0, 270.65, 110.9063},
                                      {51000.0, 270.65, 66.93887},
                                      {71000.0, 214.65, 3.956420}}};
  const Atmosphere atm;
  for (const Base& b : bases) {
    CAPTURE(b.h_m);
    // 1 mm below the base, so the layer beneath (its own lapse rate and base pressure) is the one
    // evaluated: integrating up to the next base must give that base's published pressure. Over
    // 1 mm the pressure changes by at most 1.6e-7 relative (scale height >= 6.3 km), the
    // temperature by 3e-6 K; the base pressures are printed to 7 figures (<= 5e-7 relative).
    const double z = geometricOf(b.h_m);
    const AirState below = atm.at(z - 1e-3);
    CHECK(std::abs(below.pressure_Pa / b.p_Pa - 1.0) <= 1e-6);
    CHECK(std::abs(below.temperature_K - b.t_K) <= 1e-5);
    const AirState above = atm.at(z + 1e-3);
    CHECK(std::abs(above.pressure_Pa / b.p_Pa - 1.0) <= 1e-6);
    CHECK(std::abs(above.temperature_K - b.t_K) <= 1e-5);
  }
}

TEST_CASE("atmosphere: altitude is clamped to [-5 km, 86 km], with one warning") {
  const Atmosphere atm;
  test::ExpectWarnings warnings;
  // Clamping returns exactly the end state, so equality is exact.
  CHECK(atm.at(-9000.0).pressure_Pa == atm.at(-5000.0).pressure_Pa);
  CHECK(atm.at(-9000.0).temperature_K == atm.at(-5000.0).temperature_K);
  CHECK(atm.at(120000.0).density_kgpm3 == atm.at(86000.0).density_kgpm3);
  CHECK(atm.at(120000.0).temperature_K == atm.at(86000.0).temperature_K);
  // Table I at 86 km: rho = 6.958e-6 kg/m^3 (4 figures: half a unit in the last, relative 7.2e-5).
  CHECK(std::abs(atm.at(86000.0).density_kgpm3 / 6.958e-6 - 1.0) <= 7.2e-5);
  // Out of range is said once per atmosphere, naming the altitude.
  REQUIRE(warnings.seen().size() == 1);
  CHECK(warnings.seen()[0].find("-9000 m is outside") != std::string::npos);
}

TEST_CASE("atmosphere: temperature offset moves T, keeps p, and density and a follow T") {
  AtmosphereSpec hot;
  hot.temperature_offset_K = 15.0;
  const Atmosphere standard;
  const Atmosphere hotDay(hot);
  for (double z : {0.0, 3000.0, 12000.0, 25000.0}) {
    CAPTURE(z);
    const AirState s = standard.at(z);
    const AirState h = hotDay.at(z);
    // The same arithmetic on both sides, so only rounding (a few ulp) separates them.
    CHECK(h.temperature_K == doctest::Approx(s.temperature_K + 15.0).epsilon(1e-14));
    CHECK(h.pressure_Pa == s.pressure_Pa);
    // Ideal gas at fixed p: rho ~ 1/T; a ~ sqrt(T).
    CHECK(h.density_kgpm3 ==
          doctest::Approx(s.density_kgpm3 * s.temperature_K / h.temperature_K).epsilon(1e-14));
    CHECK(
        h.speed_of_sound_mps ==
        doctest::Approx(s.speed_of_sound_mps * std::sqrt(h.temperature_K / s.temperature_K)).epsilon(1e-14));
  }
}

TEST_CASE("atmosphere: density scale multiplies density only") {
  AtmosphereSpec dense;
  dense.density_scale = 1.1;
  const Atmosphere standard;
  const Atmosphere scaled(dense);
  for (double z : {0.0, 8000.0, 40000.0}) {
    CAPTURE(z);
    const AirState s = standard.at(z);
    const AirState d = scaled.at(z);
    // One multiplication apart: a few ulp.
    CHECK(d.density_kgpm3 == doctest::Approx(1.1 * s.density_kgpm3).epsilon(1e-14));
    CHECK(d.pressure_Pa == s.pressure_Pa);
    CHECK(d.temperature_K == s.temperature_K);
    CHECK(d.speed_of_sound_mps == s.speed_of_sound_mps);
  }
}
