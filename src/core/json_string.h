#pragma once
// JSON string literals for the files chutesim writes (summary.json, campaign.json): the escapes
// JSON requires, and the inverse for reading back what was written.
#include <istream>
#include <map>
#include <string>

namespace chutesim {

std::string jsonQuoted(const std::string& s);
// The string a jsonQuoted() literal stands for; std::invalid_argument if `literal` is not one.
std::string jsonUnquoted(const std::string& literal);

// The top-level fields of a JSON object written one key per line, as chutesim writes its
// summary.json and campaign.json: key -> the value's text (a literal, a number, [..] or {..} on
// that line), trailing comma removed. Nested lines are read as fields too; callers ask for theirs.
std::map<std::string, std::string> jsonLineFields(std::istream& in);

}  // namespace chutesim
