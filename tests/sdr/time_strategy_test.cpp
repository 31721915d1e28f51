// REQ-TIME: the no-SDR reference: release on the first frame with the window open.
#include <doctest/doctest.h>

#include <string>

#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

TEST_CASE("REQ-TIME-1: the time strategy releases on the first frame with the window open") {
  TimeStrategy s;
  CHECK(std::string(s.name()) == "time");
  int released = -1;
  Decision d;
  for (int k = 0; k < 400 && released < 0; ++k) {
    NavState n = hangingState(0.3, 0.2);
    // Opens at frame 150: the window flag, not the rates, decides.
    n.window.open = k >= 150;
    n.window.time_since_open_s = n.window.open ? (k - 150) * kDt40Hz : 0.0;
    n.window.time_to_close_s = n.window.open ? 5.0 - (k - 150) * kDt40Hz : 0.0;
    d = s.step(n);
    if (d.release) released = k;
  }
  CHECK(released == 150);
  CHECK(d.reason == ReleaseReason::kWindowOpen);
  CHECK(d.events == kEventNone);
}

TEST_CASE("REQ-TIME-2: no release while the window is closed") {
  TimeStrategy s;
  for (int k = 0; k < 1000; ++k) {
    NavState n = hangingState(0.01 * k, 0.0);
    n.q_radps = std::fmod(n.q_radps, 1.0);
    CHECK_FALSE(s.step(n).release);
  }
}

TEST_CASE("REQ-GEN-6: the strategies have the names the recorder uses") {
  CHECK(std::string(TimeStrategy{}.name()) == "time");
  CHECK(std::string(BaselineStrategy{}.name()) == "baseline");
  CHECK(std::string(ModifiedStrategy{}.name()) == "modified");
}
