#pragma once
// Input quoted in a message (issue 13: one error line repeated a 7 MB attribute value): at most
// kQuotedInputChars characters of it, control and non-ASCII bytes escaped as \xNN, in single quotes,
// with the whole length said when it is cut: 'abc...' (7340032 bytes).
#include <string>
#include <string_view>

namespace chutesim {

constexpr size_t kQuotedInputChars = 60;

std::string quotedInput(std::string_view text, size_t limit = kQuotedInputChars);
// The same without the quotes (an element or column name in a location).
std::string boundedInput(std::string_view text, size_t limit = kQuotedInputChars);
// A path from the input: room for a long real one.
constexpr size_t kQuotedPathChars = 240;

}  // namespace chutesim
