#pragma once
// Shortest round-trip text for doubles (std::to_chars): the same bits always print the same
// characters, on any machine, which is what the byte-identical determinism tests rely on.
#include <string>

namespace chutesim {

// Appends the shortest representation that reads back to the same double; NaN and infinities
// print as "nan", "inf", "-inf".
void appendNumber(std::string& out, double value);
std::string formatNumber(double value);
// A number for people to read (tables, messages), never for a file: a whole number as one ("2", not
// "2.0000"), else four significant figures at most, without an exponent or trailing zeros
// ("165.2", "0.2947", "2438", "0.000123", "5.1" not "5.100"); NaN and infinities as formatNumber.
std::string peopleNumber(double value);
// A count for people with its noun: "1 case", "2 cases" (`plural` when not the noun and an s).
std::string counted(long long n, const std::string& noun, const std::string& plural = "");

}  // namespace chutesim
