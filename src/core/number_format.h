#pragma once
// Shortest round-trip text for doubles (std::to_chars): the same bits always print the same
// characters, on any machine, which is what the byte-identical determinism tests rely on.
#include <string>

namespace chutesim {

// Appends the shortest representation that reads back to the same double; NaN and infinities
// print as "nan", "inf", "-inf".
void appendNumber(std::string& out, double value);
std::string formatNumber(double value);

}  // namespace chutesim
