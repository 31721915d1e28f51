#include "core/number_format.h"

#include <charconv>
#include <cmath>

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

}  // namespace chutesim
