// Input quoted in messages is bounded and escaped (issue 13).
#include <doctest/doctest.h>

#include <string>

#include "core/quoted_input.h"

using namespace chutesim;

TEST_CASE("quoted input: short text whole, control bytes escaped, long text cut with its length") {
  CHECK(quotedInput("12.5 ft") == "'12.5 ft'");
  CHECK(quotedInput(std::string("a\nb\x01\\", 5)) == "'a\\x0ab\\x01\\x5c'");
  const std::string huge(7 * 1024 * 1024, 'x');
  const std::string q = quotedInput(huge);
  CHECK(q == "'" + std::string(kQuotedInputChars, 'x') + "...' (7340032 bytes)");
  CHECK(boundedInput(huge).size() < 100);
  CHECK(quotedInput(std::string(300, 'p'), kQuotedPathChars).size() < kQuotedPathChars + 30);
}
