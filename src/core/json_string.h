#pragma once
// The JSON values chutesim writes (summary.json, campaign.json, stress.json): string literals with the
// escapes JSON requires, and numbers by one rule. JSON that is read back goes through a real parser
// (core/json_file.h).
#include <string>

namespace chutesim {

std::string jsonQuoted(const std::string& s);

// A number as JSON: the shortest round-trip text (core/number_format.h), "-0.0" for negative zero
// (which "-0" would lose), and null for NaN and the infinities, which JSON has no text for. Every JSON number chutesim writes goes through here, so
// that every JSON output is valid JSON (issue 13: predict once printed nan).
std::string jsonNumber(double value);

}  // namespace chutesim
