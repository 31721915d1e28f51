// REQ-GEN-4: the input screen (navStateValid), the window-close rule (windowClosing) and the
// release reason names (src/sdr/strategy.h).
#include <doctest/doctest.h>

#include <initializer_list>

#include <cstring>
#include <functional>
#include <limits>
#include <string>

#include "chutesim/sdr/strategy.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using chutesim::sdr::test::hangingState;
using chutesim::sdr::test::kPi;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct FieldCase {
  const char* name;
  std::function<void(NavState&, double)> set;
};

const FieldCase kFields[] = {
    {"t_s", [](NavState& n, double v) { n.t_s = v; }},
    {"altitude_m", [](NavState& n, double v) { n.altitude_m = v; }},
    {"alpha_rad", [](NavState& n, double v) { n.alpha_rad = v; }},
    {"beta_rad", [](NavState& n, double v) { n.beta_rad = v; }},
    {"p_radps", [](NavState& n, double v) { n.p_radps = v; }},
    {"q_radps", [](NavState& n, double v) { n.q_radps = v; }},
    {"r_radps", [](NavState& n, double v) { n.r_radps = v; }},
    {"qbar_Pa", [](NavState& n, double v) { n.qbar_Pa = v; }},
    {"vinf_mps", [](NavState& n, double v) { n.vinf_mps = v; }},
    {"time_since_open_s", [](NavState& n, double v) { n.window.time_since_open_s = v; }},
    {"time_to_close_s", [](NavState& n, double v) { n.window.time_to_close_s = v; }},
};
}  // namespace

TEST_CASE("REQ-GEN-4: a nominal state is valid") { CHECK(navStateValid(hangingState(0.1, -0.05))); }

TEST_CASE("REQ-GEN-4: any non-finite field makes the state invalid") {
  for (const FieldCase& f : kFields) {
    for (double bad : {kNaN, kInf, -kInf}) {
      NavState n = hangingState(0.1, 0.0);
      f.set(n, bad);
      CAPTURE(f.name);
      CAPTURE(bad);
      CHECK_FALSE(navStateValid(n));
    }
  }
}

TEST_CASE("REQ-GEN-4: the range limits, each side of each bound") {
  struct Bound {
    const char* field;
    double ok, bad;
  };
  // alpha in [0, 2 pi): 0 valid, 2 pi not; |beta| <= pi/2; |rates| < 20; qbar in [0, 1e6];
  // V in [0, 2000]. The "bad" values sit one representable step (or a hair) past the bound.
  const double two_pi = 2.0 * kPi;
  const double half_pi = 0.5 * kPi;
  const Bound bounds[] = {
      {"alpha_rad", 0.0, -1e-12},
      {"alpha_rad", std::nextafter(two_pi, 0.0), two_pi},
      {"beta_rad", half_pi, std::nextafter(half_pi, 4.0)},
      {"beta_rad", -half_pi, std::nextafter(-half_pi, -4.0)},
      {"p_radps", std::nextafter(20.0, 0.0), 20.0},
      {"q_radps", std::nextafter(-20.0, 0.0), -20.0},
      {"r_radps", 19.99, 20.0},
      {"qbar_Pa", 0.0, -1e-9},
      {"qbar_Pa", 1e6, std::nextafter(1e6, 2e6)},
      {"vinf_mps", 0.0, -1e-9},
      {"vinf_mps", 2000.0, std::nextafter(2000.0, 3000.0)},
  };
  for (const Bound& b : bounds) {
    for (const FieldCase& f : kFields) {
      if (std::strcmp(f.name, b.field) != 0) continue;
      CAPTURE(b.field);
      NavState ok = hangingState(0.0, 0.0);
      f.set(ok, b.ok);
      CHECK(navStateValid(ok));
      NavState bad = hangingState(0.0, 0.0);
      f.set(bad, b.bad);
      CHECK_FALSE(navStateValid(bad));
    }
  }
}

TEST_CASE("REQ-GEN-3: windowClosing is the last frame before close: open and less than a period left") {
  NavState n = hangingState(0.0, 0.0);
  n.window.open = true;
  n.window.time_to_close_s = 0.03;
  CHECK_FALSE(windowClosing(n, 0.025));
  n.window.time_to_close_s = 0.0249;
  CHECK(windowClosing(n, 0.025));
  n.window.time_to_close_s = 0.025;  // exactly one frame left: the next frame is still before close
  CHECK_FALSE(windowClosing(n, 0.025));
  n.window.time_to_close_s = 0.0;
  CHECK(windowClosing(n, 0.025));
  CHECK_FALSE(windowClosing(n, 0.0));  // zero period: never "less than zero left"
  CHECK(windowClosing(n, 0.2));        // 5 Hz: 0.2 s frames
  n.window.open = false;
  CHECK_FALSE(windowClosing(n, 0.025));
  // A non-finite time to close cannot say the close is near (and must not trap).
  n.window.open = true;
  n.window.time_to_close_s = kNaN;
  CHECK_FALSE(windowClosing(n, 0.025));
  n.window.time_to_close_s = 0.01;
  CHECK_FALSE(windowClosing(n, kNaN));
}

TEST_CASE("REQ-GEN-7: every release reason has its own name") {
  const ReleaseReason all[] = {ReleaseReason::kNone,         ReleaseReason::kWindowOpen,
                               ReleaseReason::kRssCondition, ReleaseReason::kRssAndPitch,
                               ReleaseReason::kMinimumNow,   ReleaseReason::kBestOutcomeNow,
                               ReleaseReason::kForcedAtClose};
  for (ReleaseReason a : all) {
    CHECK(std::string(reasonName(a)) != "unknown");
    for (ReleaseReason b : all)
      if (a != b) CHECK(std::string(reasonName(a)) != std::string(reasonName(b)));
  }
  CHECK(std::string(reasonName(ReleaseReason::kForcedAtClose)) == "forced_at_close");
  CHECK(std::string(reasonName(ReleaseReason::kBestOutcomeNow)) == "best_outcome_now");
}
