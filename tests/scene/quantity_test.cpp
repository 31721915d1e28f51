#include <doctest/doctest.h>

#include "scene/quantity.h"
#include "scene_test_support.h"

using namespace chutesim;
using chutesim::test::inputErrorOf;

namespace {
const SourceLoc kWhere{"q.xml", 3, "riser"};
}

TEST_CASE("quantity: a number without a unit is in the default unit") {
  const Quantity q = parseQuantity("30.5", Dimension::kLength, "m", "length", kWhere);
  CHECK(q.si == 30.5);
  CHECK(q.unit == "m");
}

TEST_CASE("quantity: imperial units convert to SI (ft, lb, psf, deg)") {
  CHECK(parseQuantity("100 ft", Dimension::kLength, "m", "length", kWhere).si == doctest::Approx(30.48).epsilon(1e-14));
  CHECK(parseQuantity("100ft", Dimension::kLength, "m", "length", kWhere).si == doctest::Approx(30.48).epsilon(1e-14));
  CHECK(parseQuantity("20503 lb", Dimension::kMass, "kg", "value", kWhere).si ==
        doctest::Approx(9300.0).epsilon(1e-4));
  CHECK(parseQuantity("4 psf", Dimension::kPressure, "Pa", "qbar", kWhere).si ==
        doctest::Approx(191.521).epsilon(1e-5));
  CHECK(parseQuantity("180", Dimension::kAngle, "deg", "alpha", kWhere).si == doctest::Approx(3.14159265358979));
  CHECK(parseQuantity(" +1e-3 s ", Dimension::kTime, "s", "step", kWhere).si == 1e-3);
  CHECK(parseQuantity("0.001 1/s", Dimension::kFrequency, "1/s", "shear", kWhere).si == 0.001);
}

TEST_CASE("quantity: bad values name the attribute and what is wrong") {
  struct Bad {
    const char* text;
    const char* message;
  };
  const Bad cases[] = {
      {"", "is empty"},
      {"   ", "is empty"},
      {"nan", "not a finite number"},
      {"-inf", "not a finite number"},
      {"infinity ft", "not a finite number"},
      {"ft", "is not a number"},
      {"12.5.3", "trailing junk '.3'"},
      {"9300kg5", "trailing junk 'kg5'"},
      {"100 ft tall", "trailing junk"},
      {"100 furlong", "unknown unit 'furlong' for length (units: m, km"},
      {"100 kg", "unit 'kg' is of mass, not length"},
      {"1e999", "out of the range"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const auto e = inputErrorOf([&] { parseQuantity(c.text, Dimension::kLength, "m", "length", kWhere); });
    REQUIRE(e.has_value());
    CHECK(e->where().line == 3);
    CHECK(std::string(e->what()).find("attribute 'length'") != std::string::npos);
    CHECK(std::string(e->what()).find(c.message) != std::string::npos);
  }
}

TEST_CASE("quantity: integers take no decimals, exponents or units") {
  CHECK(parseInteger("5", "record_every", kWhere) == 5);
  CHECK(parseInteger(" -2 ", "index", kWhere) == -2);
  for (const char* bad : {"5.0", "1e3", "5 s", "", "five"}) {
    CAPTURE(bad);
    CHECK(inputErrorOf([&] { parseInteger(bad, "record_every", kWhere); }).has_value());
  }
}
