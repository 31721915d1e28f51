#include "core/json_string.h"

#include <cmath>
#include <cstdio>

#include "core/number_format.h"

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

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  // "-0" reads back as the integer 0 in JSON parsers (nlohmann, Python): "-0.0" keeps the sign.
  if (value == 0 && std::signbit(value)) return "-0.0";
  return formatNumber(value);
}

}  // namespace chutesim
