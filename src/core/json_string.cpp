#include "core/json_string.h"

#include <cstdio>
#include <stdexcept>

namespace chutesim {

std::string jsonQuoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string jsonUnquoted(const std::string& literal) {
  if (literal.size() < 2 || literal.front() != '"' || literal.back() != '"') {
    throw std::invalid_argument("not a JSON string: " + literal);
  }
  std::string out;
  const size_t end = literal.size() - 1;
  for (size_t i = 1; i < end; ++i) {
    if (literal[i] != '\\') {
      out += literal[i];
      continue;
    }
    if (++i >= end) throw std::invalid_argument("JSON string ends in an escape: " + literal);
    switch (literal[i]) {
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'u': {
        // Only the control characters jsonQuoted() writes: \u00XX.
        if (i + 4 >= end || literal.compare(i + 1, 2, "00") != 0) throw std::invalid_argument("unsupported escape in " + literal);
        out += static_cast<char>(std::stoi(literal.substr(i + 3, 2), nullptr, 16));
        i += 4;
        break;
      }
      default: out += literal[i];
    }
  }
  return out;
}

std::map<std::string, std::string> jsonLineFields(std::istream& in) {
  std::map<std::string, std::string> fields;
  std::string line;
  while (std::getline(in, line)) {
    const size_t open = line.find('"');
    const size_t colon = line.find("\": ");
    if (open == std::string::npos || colon == std::string::npos || open > colon) continue;
    std::string value = line.substr(colon + 3);
    if (!value.empty() && value.back() == ',') value.pop_back();
    fields.emplace(line.substr(open + 1, colon - open - 1), value);
  }
  return fields;
}

}  // namespace chutesim
