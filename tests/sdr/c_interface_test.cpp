// The C interface (chutesim/sdr.h, issue 16): a handle decides frame by frame as the C++ strategy
// the factory builds from the same numbers, a step allocates nothing, and every misuse is a status.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "chutesim/sdr.h"
#include "chutesim/sdr/strategy_factory.h"
#include "chutesim/version.h"
#include "counting_allocator.h"
#include "strategy_test_support.h"
#include "vehicle_data_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

namespace {

chutesim_sdr_nav cNav(const NavState& n) {
  chutesim_sdr_nav c;
  std::memset(&c, 0, sizeof c);
  c.t_s = n.t_s;
  c.altitude_m = n.altitude_m;
  c.alpha_rad = n.alpha_rad;
  c.beta_rad = n.beta_rad;
  c.p_radps = n.p_radps;
  c.q_radps = n.q_radps;
  c.r_radps = n.r_radps;
  c.qbar_Pa = n.qbar_Pa;
  c.vinf_mps = n.vinf_mps;
  c.window_open = n.window.open ? 1 : 0;
  c.time_since_open_s = n.window.time_since_open_s;
  c.time_to_close_s = n.window.time_to_close_s;
  return c;
}

NavState frame(int k) {
  NavState n = pitchOscillation(k * kDt40Hz, 0.3, 2.0 * kPi / 2.18, 1.0, 12.0);
  n.r_radps = 0.05 * std::cos(0.7 * k * kDt40Hz);
  n.qbar_Pa = kQbar;
  n.vinf_mps = kVinf;
  if (k % 41 == 0) n.q_radps = std::numeric_limits<double>::quiet_NaN();  // an invalid frame now and then
  return n;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST_CASE("C interface: every strategy decides as the C++ one from the same numbers, and a step allocates nothing") {
  const LinearVehicleData data;
  ReleaseSettings settings;
  settings.free_flight_horizon_s = 2.9;
  for (const char* name : {"time", "baseline", "modified", "predictor", "robust"}) {
    const std::string label = name;
    CAPTURE(label);
    chutesim_sdr* handle = nullptr;
    const char* field = "unset";
    REQUIRE(chutesim_sdr_create(name, &data.vehicle, &settings, &handle, &field) == CHUTESIM_SDR_OK);
    REQUIRE(handle != nullptr);
    CHECK(std::string(field).empty());
    CHECK(std::string(chutesim_sdr_strategy_name(handle)) == name);
    BuiltStrategy cpp = makeStrategy(name, data.vehicle, settings);
    REQUIRE(cpp.status.ok());

    int releases = 0, mismatches = 0, invalid = 0, last_reason = -1;
    const std::size_t before = chutesim::test::allocationCount();
    for (int pass = 0; pass < 2; ++pass) {  // the second after reset: a new flight, the same answers
      REQUIRE(chutesim_sdr_reset(handle) == CHUTESIM_SDR_OK);
      cpp.strategy->reset();
      for (int k = 0; k < 480; ++k) {
        const NavState n = frame(k);
        const chutesim_sdr_nav c = cNav(n);
        chutesim_sdr_decision out;
        REQUIRE(chutesim_sdr_step(handle, &c, &out) == CHUTESIM_SDR_OK);
        const Decision d = cpp.strategy->step(n);
        const Telemetry& t = d.telemetry;
        const bool alike = out.release == (d.release ? 1 : 0) && out.reason == static_cast<int>(d.reason) &&
                           out.events == d.events && same(out.t_go_s, t.t_go_s) && same(out.rss_pct, t.rss_pct) &&
                           same(out.pitch_pct, t.pitch_pct) && same(out.score_best_deg, t.score_best_deg) &&
                           same(out.energy_min_J, t.energy_min_J) && out.predictor_steps == t.predictor_steps &&
                           ((out.known & CHUTESIM_SDR_KNOWN_RSS_PCT) != 0) == t.rss_pct_known &&
                           ((out.known & CHUTESIM_SDR_KNOWN_SCORE) != 0) == t.score_known;
        mismatches += alike ? 0 : 1;
        invalid += (out.events & CHUTESIM_SDR_EVENT_INVALID_INPUT) ? 1 : 0;
        if (out.release) {
          ++releases;
          last_reason = out.reason;
          break;
        }
      }
    }
    const std::size_t after = chutesim::test::allocationCount();
    CHECK(after - before == 0);
    CHECK(mismatches == 0);
    CHECK(releases == 2);
    CHECK(invalid > 0);
    CHECK(std::string(chutesim_sdr_reason_name(last_reason)) != "unknown reason");
    chutesim_sdr_destroy(handle);
  }
}

TEST_CASE("C interface: misuse is a status, never a crash") {
  const LinearVehicleData data;
  chutesim_sdr_settings settings;
  chutesim_sdr_default_settings(&settings);
  CHECK(settings.rate_hz == 40.0);
  chutesim_sdr* handle = reinterpret_cast<chutesim_sdr*>(&settings);  // must be overwritten
  const char* field = nullptr;
  CHECK(chutesim_sdr_create("apex_forward", &data.vehicle, &settings, &handle, &field) == CHUTESIM_SDR_UNKNOWN_STRATEGY);
  CHECK(handle == nullptr);
  CHECK(std::string(field) == "strategy");
  CHECK(chutesim_sdr_create(nullptr, &data.vehicle, &settings, &handle, &field) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(std::string(field) == "strategy");
  CHECK(chutesim_sdr_create("baseline", nullptr, &settings, &handle, nullptr) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(chutesim_sdr_create("baseline", &data.vehicle, nullptr, &handle, &field) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(std::string(field) == "settings");
  CHECK(chutesim_sdr_create("baseline", &data.vehicle, &settings, nullptr, &field) == CHUTESIM_SDR_NULL_ARGUMENT);
  // The robust strategy needs its vehicle-specific horizon.
  CHECK(chutesim_sdr_create("robust", &data.vehicle, &settings, &handle, &field) == CHUTESIM_SDR_BAD_PARAMETER);
  CHECK(std::string(field) == "settings.free_flight_horizon_s");
  CHECK(handle == nullptr);

  REQUIRE(chutesim_sdr_create("baseline", &data.vehicle, &settings, &handle, nullptr) == CHUTESIM_SDR_OK);
  chutesim_sdr_decision out;
  const chutesim_sdr_nav nav = cNav(frame(1));
  CHECK(chutesim_sdr_step(nullptr, &nav, &out) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(chutesim_sdr_step(handle, nullptr, &out) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(chutesim_sdr_step(handle, &nav, nullptr) == CHUTESIM_SDR_NULL_ARGUMENT);
  CHECK(chutesim_sdr_reset(nullptr) == CHUTESIM_SDR_NULL_ARGUMENT);
  chutesim_sdr_destroy(handle);
  chutesim_sdr_destroy(nullptr);

  CHECK(std::string(chutesim_sdr_status_name(CHUTESIM_SDR_BAD_TABLE)) == "bad table");
  CHECK(std::string(chutesim_sdr_status_name(99)) == "unknown status");
  CHECK(std::string(chutesim_sdr_reason_name(-1)) == "unknown reason");
  CHECK(std::string(chutesim_sdr_reason_name(CHUTESIM_SDR_REASON_FORCED_AT_CLOSE)) ==
        reasonName(ReleaseReason::kForcedAtClose));
  CHECK(std::string(chutesim_sdr_strategy_name(nullptr)).empty());
  CHECK(std::string(chutesim_sdr_version()) == CHUTESIM_VERSION);
}
