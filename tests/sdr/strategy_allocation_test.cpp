// REQ-GEN-1: no heap allocation after construction: reset() and step() of every strategy allocate
// nothing (the test_sdr binary counts every operator new, tests/sdr/counting_allocator.h).
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <limits>

#include "counting_allocator.h"
#include "chutesim/sdr/strategies.h"
#include "strategy_test_support.h"

using namespace chutesim::sdr;
using namespace chutesim::sdr::test;

TEST_CASE("REQ-GEN-1: thousands of step() calls allocate nothing, for every strategy") {
  TimeStrategy time_s;
  BaselineStrategy base_s;
  ModifiedStrategy mod_s;
  Strategy* all[] = {&time_s, &base_s, &mod_s};
  const double omega = 2.0 * kPi / 2.18;
  int releases = 0;
  int invalid = 0;

  const std::size_t before = chutesim::test::allocationCount();
  for (Strategy* s : all) {
    s->reset();
    // 4000 frames (100 s at 40 Hz) through every path: before, in and after the window, valid
    // and invalid frames, releases, fallback and forced close.
    for (int k = 0; k < 4000; ++k) {
      const double t = k * kDt40Hz;
      NavState n = pitchOscillation(t, 0.3, omega, 3.0, 90.0);
      n.r_radps = 0.1 * std::cos(1.3 * omega * t);
      if (k % 97 == 0) n.q_radps = std::numeric_limits<double>::quiet_NaN();
      if (k % 89 == 0) n.beta_rad = 3.0;
      const Decision d = s->step(n);
      releases += d.release ? 1 : 0;
      invalid += (d.events & kEventInvalidInput) ? 1 : 0;
    }
    s->reset();
  }
  const std::size_t after = chutesim::test::allocationCount();

  CHECK(after - before == 0);
  CHECK(releases > 0);  // the paths that release were exercised
  CHECK(invalid > 0);
}

TEST_CASE("REQ-GEN-1: the counter does count (the allocation test can fail)") {
  const std::size_t before = chutesim::test::allocationCount();
  // A direct call of the replaceable operator new (a new-expression may be elided by the optimizer).
  void* p = ::operator new(16);
  const std::size_t after = chutesim::test::allocationCount();
  ::operator delete(p);
  CHECK(after - before == 1);
}
