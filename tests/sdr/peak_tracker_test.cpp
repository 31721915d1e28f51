// REQ-PT: the peak and trough tracker of paper III.A (src/sdr/peak_tracker.h).
#include "chutesim/sdr/peak_tracker.h"

#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

using chutesim::sdr::PeakTracker;

namespace {
void feed(PeakTracker& t, std::initializer_list<double> samples) {
  for (double s : samples) t.add(s);
}
}  // namespace

TEST_CASE("REQ-PT-1: an extremum is the sample where the difference changes sign") {
  PeakTracker t;
  feed(t, {0.0, 1.0, 2.0});
  CHECK_FALSE(t.hasPeak());
  CHECK_FALSE(t.hasTrough());
  CHECK(t.increasing());
  t.add(1.5);  // turns down: 2.0 was a peak
  CHECK(t.hasPeak());
  CHECK(t.peak() == 2.0);
  CHECK(t.decreasing());
  CHECK_FALSE(t.hasTrough());
  feed(t, {0.5, -0.25, 0.75});  // turns up: -0.25 was a trough
  CHECK(t.hasTrough());
  CHECK(t.trough() == -0.25);
  CHECK(t.increasing());
  feed(t, {3.0, 2.5});  // the most recent peak replaces the older one
  CHECK(t.peak() == 3.0);
  CHECK(t.trough() == -0.25);
}

TEST_CASE("REQ-PT-1: the first sample is no extremum, and a monotonic signal has none") {
  PeakTracker t;
  t.add(5.0);
  CHECK_FALSE(t.increasing());
  CHECK_FALSE(t.decreasing());
  for (int i = 0; i < 100; ++i) t.add(5.0 - 0.1 * i);
  CHECK(t.decreasing());
  CHECK_FALSE(t.hasPeak());
  CHECK_FALSE(t.hasTrough());
  CHECK(t.percent() == -1.0);
}

TEST_CASE("REQ-PT-2: equal samples keep the previous trend; a plateau is one extremum") {
  PeakTracker t;
  feed(t, {0.0, 1.0, 1.0, 1.0});
  CHECK(t.increasing());  // the plateau keeps the rising trend
  CHECK_FALSE(t.hasPeak());
  t.add(0.5);
  CHECK(t.hasPeak());
  CHECK(t.peak() == 1.0);
  feed(t, {0.2, 0.2, 0.2});
  CHECK(t.decreasing());
  CHECK_FALSE(t.hasTrough());
  t.add(0.2);
  CHECK_FALSE(t.hasTrough());  // still level: no change of sign yet
  t.add(0.3);
  CHECK(t.hasTrough());
  CHECK(t.trough() == 0.2);
  // A plateau inside a monotonic run is no extremum.
  feed(t, {0.4, 0.4, 0.6});
  CHECK(t.peak() == 1.0);
  CHECK(t.trough() == 0.2);
}

TEST_CASE("REQ-PT-3: percent is 100 at the last peak, 0 at the last trough, linear between") {
  PeakTracker t;
  feed(t, {0.0, 4.0, 1.0, 3.0});  // peak 4, trough 1, current 3
  // Exact in binary: (3 - 1) / (4 - 1) * 100 rounds once; tolerance is that one rounding.
  CHECK(t.percent() == doctest::Approx(200.0 / 3.0).epsilon(1e-15));
  t.add(4.0);
  CHECK(t.percent() == 100.0);
  t.add(1.0);  // peak at 4 again (same value), current at the trough value
  CHECK(t.percent() == 0.0);
  t.add(0.0);  // below the last trough: a genuine negative percentage
  CHECK(t.percent() == -100.0 / 3.0);
  t.add(7.0);  // new trough 0, current above the last peak 4
  CHECK(t.trough() == 0.0);
  CHECK(t.percent() == 175.0);
}

TEST_CASE("REQ-PT-4: percent is -1 until both a peak and a trough exist") {
  PeakTracker t;
  feed(t, {0.0, 2.0, 1.0});
  CHECK(t.hasPeak());
  CHECK_FALSE(t.hasTrough());
  CHECK(t.percent() == -1.0);
  t.add(1.5);
  CHECK(t.hasTrough());
  CHECK(t.percent() == 50.0);  // (1.5 - 1) / (2 - 1): exact in binary
  // The most recent peak and trough are joined by a strictly monotonic run, so the peak is above
  // the trough whenever both exist, and percent() is then always known. An irregular signal
  // (a sum of incommensurate sines) checks it over many extrema.
  PeakTracker u;
  int extrema_checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const double x = std::sin(0.37 * i) + 0.6 * std::sin(1.91 * i + 0.3) + 0.2 * std::sin(5.3 * i);
    u.add(x);
    if (u.hasPeak() && u.hasTrough()) {
      ++extrema_checked;
      CHECK(u.peak() > u.trough());
    }
  }
  CHECK(extrema_checked > 4000);
}

TEST_CASE("REQ-PT-5: reset forgets the history") {
  PeakTracker t;
  feed(t, {0.0, 4.0, 1.0, 3.0});
  t.reset();
  CHECK_FALSE(t.hasPeak());
  CHECK_FALSE(t.hasTrough());
  CHECK_FALSE(t.increasing());
  CHECK_FALSE(t.decreasing());
  CHECK(t.percent() == -1.0);
  t.add(2.0);
  CHECK_FALSE(t.increasing());  // the first sample after reset has no predecessor
}
