#include "core/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace chutesim {

void appendNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

std::string formatNumber(double value) {
  std::string s;
  appendNumber(s, value);
  return s;
}

std::string peopleNumber(double value) {
  if (!std::isfinite(value)) return formatNumber(value);
  char buf[64];
  if (value == std::trunc(value) && std::fabs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
  } else {
    const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(value))));
    const int decimals = magnitude >= 3 ? 0 : 3 - magnitude;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    // "5.100" claims a precision the number never had: trailing zeros go, and a bare point.
    std::string text = buf;
    if (text.find('.') != std::string::npos) {
      text.erase(text.find_last_not_of('0') + 1);
      if (text.back() == '.') text.pop_back();
    }
    return text == "-0" ? "0" : text;
  }
  // "-0" reads as a sign error to a person.
  return std::string(buf) == "-0" ? "0" : buf;
}

std::string counted(long long n, const std::string& noun, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

}  // namespace chutesim
