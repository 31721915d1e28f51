// JSON string literals: what jsonQuoted writes, jsonUnquoted reads back exactly.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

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
    CHECK(jsonUnquoted(jsonQuoted(s)) == s);
  }
}

TEST_CASE("json strings: what is not a literal jsonQuoted writes is refused") {
  CHECK_THROWS_AS(jsonUnquoted("no quotes"), std::invalid_argument);
  CHECK_THROWS_AS(jsonUnquoted("\"open"), std::invalid_argument);
  CHECK_THROWS_AS(jsonUnquoted("\"ends in \\\""), std::invalid_argument);
  CHECK_THROWS_AS(jsonUnquoted("\"\\u12\""), std::invalid_argument);
  CHECK_THROWS_AS(jsonUnquoted("\"\\u00A\""), std::invalid_argument);  // three digits: the quote is no digit
  CHECK_THROWS_AS(jsonUnquoted("\"\\u0100\""), std::invalid_argument);
}
