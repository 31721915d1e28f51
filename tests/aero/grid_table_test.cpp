#include "aero/grid_table.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "core/number_format.h"
#include "core/splitmix64.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/input_error.h"

using namespace chutesim;

namespace {

// A function bilinear interpolation reproduces exactly: a + b x + c y + d x y.
double bilinear(double x, double y) { return 2.0 + 3.0 * x - 0.5 * y + 0.25 * x * y; }

// Round-off for values of order 1-100 from a few products and sums: doctest::Approx applies it as
// 1e-12 (1 + |value|), some thousands of ulp, far below any interpolation error it must catch.
constexpr double kRoundOff = 1e-12;

std::string bilinearCsv(const std::vector<double>& xs, const std::vector<double>& ys) {
  std::string s = "# comment line\nx_deg, mach ,f,g\n";
  for (double x : xs) {
    for (double y : ys) {
      s += std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(bilinear(x, y)) + "," +
           std::to_string(-x) + "\n";
    }
  }
  return s;
}

GridTable parse2(const std::string& text) {
  return GridTable::parse(text, "bad.csv", {"alpha_deg", "mach"}, {"CA"});
}
GridTable parse1(const std::string& text) {
  return GridTable::parse(text, "bad.csv", {"alpha_total_deg"}, {"Cmq"});
}

}  // namespace

TEST_CASE("grid table: bilinear interpolation is exact on bilinear data, on a non-uniform grid") {
  // Axis values exactly representable in std::to_string's 6 decimals, so the table holds the function.
  const std::vector<double> xs = {-10.0, 0.0, 2.5, 7.5, 30.0};
  const std::vector<double> ys = {0.1, 0.3, 0.9};
  const GridTable t = GridTable::parse(bilinearCsv(xs, ys), "lin.csv", {"x_deg", "mach"}, {"g", "f"});
  CHECK(t.axis(0).size() == xs.size());
  CHECK(t.axis(1).size() == ys.size());
  for (double x : {-10.0, -3.3, 0.0, 1.1, 2.5, 5.0, 29.9, 30.0}) {
    CAPTURE(x);
    for (double y : {0.1, 0.17, 0.3, 0.55, 0.9}) {
      CAPTURE(y);
      CHECK(t.eval(1, x, y) == doctest::Approx(bilinear(x, y)).epsilon(kRoundOff));
      CHECK(t.eval(0, x, y) == doctest::Approx(-x).epsilon(kRoundOff));  // value order follows `values`
    }
  }
}

TEST_CASE("grid table: one axis, clamped at both ends") {
  const GridTable t = parse1("alpha_total_deg,Cmq\n0,1\n10,3\n30,-1\n");
  CHECK(t.eval(0, 5.0) == doctest::Approx(2.0).epsilon(kRoundOff));
  CHECK(t.eval(0, 20.0) == doctest::Approx(1.0).epsilon(kRoundOff));
  // Outside the grid the end value holds (exact: no arithmetic on the end value).
  CHECK(t.eval(0, -50.0) == 1.0);
  CHECK(t.eval(0, 31.0) == -1.0);
  CHECK(t.eval(0, 1e300) == -1.0);
}

TEST_CASE("grid table: two axes clamp independently") {
  const GridTable t =
      GridTable::parse(bilinearCsv({0.0, 10.0}, {0.1, 0.9}), "c.csv", {"x_deg", "mach"}, {"f", "g"});
  CHECK(t.eval(0, -5.0, 0.5) == doctest::Approx(bilinear(0.0, 0.5)).epsilon(kRoundOff));
  CHECK(t.eval(0, 15.0, 0.5) == doctest::Approx(bilinear(10.0, 0.5)).epsilon(kRoundOff));
  CHECK(t.eval(0, 5.0, 0.0) == doctest::Approx(bilinear(5.0, 0.1)).epsilon(kRoundOff));
  CHECK(t.eval(0, 5.0, 2.0) == doctest::Approx(bilinear(5.0, 0.9)).epsilon(kRoundOff));
  CHECK(t.eval(0, 99.0, 99.0) == doctest::Approx(bilinear(10.0, 0.9)).epsilon(kRoundOff));
}

TEST_CASE("grid table: a periodic first axis wraps instead of clamping") {
  // 0..360 with the 360 row repeating the 0 row, as the capsule alpha table does.
  GridTable t = parse1("alpha_total_deg,Cmq\n0,0\n90,1\n180,0\n270,-1\n360,0\n");
  CHECK(t.eval(0, -45.0) == 0.0);  // clamped before setPeriodic: the first value
  t.setPeriodic(360.0);
  // The wrap subtracts multiples of 360 in floating point: a few ulp of 720 on values of order 1.
  CHECK(t.eval(0, -45.0) == doctest::Approx(-0.5).epsilon(kRoundOff));
  CHECK(t.eval(0, 405.0) == doctest::Approx(0.5).epsilon(kRoundOff));
  CHECK(t.eval(0, 720.0 + 135.0) == doctest::Approx(0.5).epsilon(kRoundOff));
  CHECK(t.eval(0, -720.0 - 90.0) == doctest::Approx(-1.0).epsilon(kRoundOff));
  CHECK(t.eval(0, 360.0) == doctest::Approx(0.0));

  // A table that stops short of a full period closes the gap from its last point to its first.
  GridTable open = parse1("alpha_total_deg,Cmq\n0,4\n90,1\n180,0\n270,2\n");
  open.setPeriodic(360.0);
  CHECK(open.eval(0, 315.0) == doctest::Approx(3.0).epsilon(kRoundOff));
  CHECK(open.eval(0, -45.0) == doctest::Approx(3.0).epsilon(kRoundOff));
  CHECK(open.eval(0, 360.0) == doctest::Approx(4.0).epsilon(kRoundOff));
}

TEST_CASE("grid table: tolerated formatting") {
  // Columns in any order, spaces, CRLF line ends, blank lines, '+' signs and exponents.
  const GridTable t = GridTable::parse("Cmq , alpha_total_deg\r\n\r\n  +1e0, 0\r\n# note\r\n3.0E+00 ,2\r\n",
                                       "fmt.csv", {"alpha_total_deg"}, {"Cmq"});
  CHECK(t.eval(0, 1.0) == doctest::Approx(2.0).epsilon(kRoundOff));
}

TEST_CASE("grid table: an evenly spaced axis finds the searched cell, bit for bit, nodes included") {
  // 0, 2.5, ..., 360 (the shipped alpha tables' spacing: 2.5 is not exact in binary multiples of
  // 0.1 but is here; 0.1 steps are the inexact case, as the Mach axes' 0.2).
  for (const double step : {2.5, 0.1, 0.2}) {
    std::string csv = "x_deg,f\n";
    std::vector<double> xs, fs;
    for (int k = 0; k <= 144; ++k) {
      xs.push_back(k * step);
      fs.push_back(std::sin(0.37 * k) + 0.01 * k);
      csv += formatNumber(xs.back()) + "," + formatNumber(fs.back()) + "\n";
    }
    const GridTable t = GridTable::parse(csv, "even.csv", {"x_deg"}, {"f"});
    // The axis as the table read it (its text form): the reference's cells use the same values.
    const std::vector<double>& axis = t.axis(0);
    std::uint64_t state = 99;
    for (int trial = 0; trial < 20000; ++trial) {
      double x = axis.back() * static_cast<double>(splitMix64Next(state) >> 11) * 0x1.0p-53;
      if (trial % 4 == 0) x = axis[static_cast<size_t>(trial / 4) % axis.size()];  // exactly on a node
      if (trial % 4 == 1) x = std::nextafter(axis[static_cast<size_t>(trial / 4) % axis.size()], 0.0);
      size_t i = 0;
      while (i + 2 < axis.size() && axis[i + 1] <= x) ++i;  // the cell by a linear search
      const double w = (x - axis[i]) / (axis[i + 1] - axis[i]);
      double expected = 0;
      if (!(x > axis.front())) {
        expected = fs.front();
      } else if (x >= axis.back()) {
        expected = fs.back();
      } else {
        // The table's values as read back.
        expected = t.eval(0, axis[i]) + w * (t.eval(0, axis[i + 1]) - t.eval(0, axis[i]));
      }
      CAPTURE(x);
      CHECK(t.eval(0, x) == expected);
    }
  }
}

TEST_CASE("grid table: an optional axis is the second axis only when the header names it") {
  // Without the column: one axis, and the second coordinate is ignored.
  const GridTable one = GridTable::parse("alpha_total_deg,Cmq\n0,-1\n10,-3\n", "one.csv", {"alpha_total_deg"},
                                         {"Cmq"}, "mach");
  CHECK(one.axisCount() == 1);
  CHECK(one.eval(0, 5.0, 0.3) == doctest::Approx(-2.0).epsilon(kRoundOff));
  CHECK(one.eval(0, 5.0, 2.0) == one.eval(0, 5.0));
  // With it, in any column: a rectangular grid on both, checked like any two-axis table.
  const GridTable two = GridTable::parse("Cmq,mach,alpha_total_deg\n-1,0.2,0\n-2,1.2,0\n-3,0.2,10\n-6,1.2,10\n",
                                         "two.csv", {"alpha_total_deg"}, {"Cmq"}, "mach");
  REQUIRE(two.axisCount() == 2);
  CHECK(two.eval(0, 5.0, 0.2) == doctest::Approx(-2.0).epsilon(kRoundOff));
  CHECK(two.eval(0, 5.0, 0.7) == doctest::Approx(-3.0).epsilon(kRoundOff));
  CHECK_THROWS_WITH(GridTable::parse("alpha_total_deg,mach,Cmq\n0,0.2,-1\n0,1.2,-2\n10,0.2,-3\n", "torn.csv",
                                     {"alpha_total_deg"}, {"Cmq"}, "mach"),
                    doctest::Contains("torn.csv:4"));
}

TEST_CASE("grid table: every malformed table names the file and the line") {
  struct BadTable {
    const char* kind;
    bool two_axes;
    std::string text;
    int line;             // 1-based line the error must name
    const char* message;  // substring the message must contain
  };
  const std::string h2 = "alpha_deg,mach,CA\n";
  const std::vector<BadTable> corpus = {
      {"empty file", true, "", 1, "empty table"},
      {"comments only", true, "# a\n# b\n\n", 3, "empty table"},
      {"unknown column", true, "# lead comment\nalpha_deg,mach,CA,CX\n0,0,0,0\n", 2, "unknown column 'CX'"},
      {"missing column", true, "alpha_deg,CA\n0,1\n", 1, "missing column 'mach'"},
      {"duplicate column", true, "alpha_deg,mach,CA,CA\n", 1, "duplicate column 'CA'"},
      {"empty column name", true, "alpha_deg,,mach,CA\n", 1, "empty column name"},
      {"header only", true, h2 + "# nothing\n", 1, "no data rows"},
      {"non-numeric", true, h2 + "0,0.1,1\n# c\n0,0.3,abc\n", 4, "non-numeric value 'abc' in column 'CA'"},
      {"trailing garbage", true, h2 + "0,0.1,1.5x\n", 2, "non-numeric value '1.5x'"},
      {"empty field", true, h2 + "0,,1\n", 2, "non-numeric value '' in column 'mach'"},
      {"NaN", true, h2 + "0,0.1,1\n0,0.3,nan\n", 3, "non-finite value 'nan'"},
      {"infinity", true, h2 + "0,0.1,-inf\n", 2, "non-finite value '-inf'"},
      {"ragged row", true, h2 + "0,0.1,1\n0,0.3\n", 3, "ragged row: expected 3 fields, found 2"},
      {"long row", true, h2 + "0,0.1,1,7\n", 2, "ragged row: expected 3 fields, found 4"},
      {"grid not full, middle block", true, h2 + "0,0.1,1\n0,0.3,1\n5,0.1,1\n10,0.1,1\n10,0.3,1\n", 5,
       "grid not full: alpha_deg = 5 has 1 of 2 mach values"},
      {"grid not full, last block", true, h2 + "0,0.1,1\n0,0.3,1\n0,0.5,1\n5,0.1,1\n5,0.3,1\n", 6,
       "grid not full: alpha_deg = 5 has 2 of 3 mach values"},
      {"grid not rectangular", true, h2 + "0,0.1,1\n0,0.3,1\n5,0.1,1\n5,0.5,1\n", 5,
       "grid not rectangular: expected mach = 0.3, found 0.5"},
      {"first axis not increasing", true, h2 + "5,0.1,1\n5,0.3,1\n0,0.1,1\n0,0.3,1\n", 4,
       "axis 'alpha_deg' not strictly increasing"},
      {"second axis not increasing", true, h2 + "0,0.3,1\n0,0.1,1\n", 3,
       "axis 'mach' not strictly increasing"},
      {"one point on the first axis", true, h2 + "0,0.1,1\n0,0.3,1\n", 1,
       "axis 'alpha_deg' needs at least 2 points, found 1"},
      {"one point on the second axis", true, h2 + "0,0.1,1\n5,0.1,1\n", 1,
       "axis 'mach' needs at least 2 points, found 1"},
      {"one-axis repeat", false, "alpha_total_deg,Cmq\n0,1\n1,1\n1,2\n", 4,
       "axis 'alpha_total_deg' not strictly increasing"},
      {"one-axis single row", false, "alpha_total_deg,Cmq\n0,1\n", 1, "needs at least 2 points, found 1"},
  };
  for (const BadTable& bad : corpus) {
    CAPTURE(bad.kind);
    bool threw = false;
    try {
      (void)(bad.two_axes ? parse2(bad.text) : parse1(bad.text));
    } catch (const InputError& e) {
      threw = true;
      CHECK(e.where().file == "bad.csv");
      CHECK(e.where().line == bad.line);
      CHECK(e.message().find(bad.message) != std::string::npos);
      CHECK(std::string(e.what()).find("bad.csv:" + std::to_string(bad.line)) == 0);
    }
    CHECK(threw);
  }
}

TEST_CASE("grid table: an unreadable file is an input error naming it") {
  const std::string path = "/nonexistent/chutesim/no_such_table.csv";
  bool threw = false;
  try {
    (void)GridTable::load(path, {"alpha_total_deg"}, {"Cmq"});
  } catch (const InputError& e) {
    threw = true;
    CHECK(e.where().file == path);
    CHECK(e.message().find("cannot read table file") != std::string::npos);
  }
  CHECK(threw);
}

TEST_CASE("grid table: a device or a directory is refused, never read") {
  // /dev/zero would never end and a directory has no content: both must be refused up front.
  for (const std::string path : {"/dev/zero", "/"}) {
    CAPTURE(path);
    bool threw = false;
    try {
      (void)GridTable::load(path, {"alpha_total_deg"}, {"Cmq"});
    } catch (const InputError& e) {
      threw = true;
      CHECK(e.message().find("is not a regular file") != std::string::npos);
    }
    CHECK(threw);
  }
}
