// The JSON chutesim writes: string literals and numbers, each read back by an independent parser
// (nlohmann::json), which must give the value written.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_string.h"

using namespace chutesim;

TEST_CASE("json strings: quotes, backslashes and control characters are escaped and read back") {
  CHECK(jsonQuoted("plain") == "\"plain\"");
  CHECK(jsonQuoted("a \"b\" \\ c") == "\"a \\\"b\\\" \\\\ c\"");
  CHECK(jsonQuoted("line\nnext\ttab") == "\"line\\nnext\\ttab\"");
  CHECK(jsonQuoted(std::string("bell\x07", 5)) == "\"bell\\u0007\"");
  for (const std::string& s : {std::string(""), std::string("out dir/with spaces; and 'quotes'"),
                              std::string("a \"b\" \\ c\n\t\x01\x1f end"), std::string("caf\xc3\xa9")}) {
    CAPTURE(s);
    CHECK(nlohmann::json::parse(jsonQuoted(s)).get<std::string>() == s);
  }
}

TEST_CASE("json numbers: finite values read back to the same bits, the rest are null") {
  for (const double v : {0.0, -0.0, 1.0 / 3.0, 6.02214076e23, -4.9e-324, std::numeric_limits<double>::max()}) {
    CAPTURE(v);
    const nlohmann::json j = nlohmann::json::parse(jsonNumber(v));
    REQUIRE(j.is_number());
    CHECK(j.get<double>() == v);
    CHECK(std::signbit(j.get<double>()) == std::signbit(v));
  }
  for (const double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    CHECK(jsonNumber(v) == "null");
    CHECK(nlohmann::json::parse(jsonNumber(v)).is_null());
  }
}
