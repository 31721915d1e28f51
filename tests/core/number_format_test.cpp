// Numbers for files (shortest round trip) and for people (rounded, never a false precision).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "core/number_format.h"

namespace chutesim::test {

TEST_CASE("a number for people: whole numbers whole, else four figures at most, no trailing zeros") {
  CHECK(peopleNumber(2.0) == "2");
  CHECK(peopleNumber(1.0) == "1");
  CHECK(peopleNumber(-0.0) == "0");
  CHECK(peopleNumber(165.24) == "165.2");
  CHECK(peopleNumber(0.29474) == "0.2947");
  CHECK(peopleNumber(2438.4) == "2438");
  CHECK(peopleNumber(0.000123) == "0.000123");
  // Issue 17: "5.100 frames/s" and "10.033333333333333 s of video" claimed a precision never there.
  CHECK(peopleNumber(5.1) == "5.1");
  CHECK(peopleNumber(10.033333333333333) == "10.03");
  CHECK(peopleNumber(15.10) == "15.1");
  CHECK(peopleNumber(0.5) == "0.5");
  CHECK(peopleNumber(-2.50) == "-2.5");
  CHECK(peopleNumber(-0.00001) == "-0.00001");
  CHECK(peopleNumber(-0.000001) == "-0.000001");
  CHECK(peopleNumber(std::numeric_limits<double>::quiet_NaN()) == formatNumber(std::nan("")));
}

TEST_CASE("a count for people takes its noun's number") {
  CHECK(counted(1, "case") == "1 case");
  CHECK(counted(2, "case") == "2 cases");
  CHECK(counted(0, "thread") == "0 threads");
  CHECK(counted(1, "strategy", "strategies") == "1 strategy");
  CHECK(counted(4, "strategy", "strategies") == "4 strategies");
}

}  // namespace chutesim::test
