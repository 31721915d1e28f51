#pragma once
// Text fields of the CSV files chutesim writes, quoted as core/csv_reader.h reads them back: a
// field in double quotes may hold commas, and "" is a quote.
#include <string>
#include <string_view>

namespace chutesim {

// Quoted only when it must be (a comma, a quote or a line break in it): names and event details.
std::string csvField(std::string_view text);

// Always quoted and on one line (a line break becomes a space): free-text diagnostics, so that a
// row stays one line whatever a message holds.
std::string csvQuotedLine(std::string_view text);

}  // namespace chutesim
