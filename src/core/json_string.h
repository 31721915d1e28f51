#pragma once
// JSON string literals for the files chutesim writes (summary.json, campaign.json): the escapes
// JSON requires, and the inverse for reading back what was written.
#include <string>

namespace chutesim {

std::string jsonQuoted(const std::string& s);
// The string a jsonQuoted() literal stands for; std::invalid_argument if `literal` is not one.
std::string jsonUnquoted(const std::string& literal);

}  // namespace chutesim
