#include "core/checked_number.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/quoted_input.h"

namespace chutesim {

double checkedNumber(std::string_view text, const SourceLoc& at, NonFinite rule) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw InputError(at, quotedInput(text) + " is not a number");
  }
  if (rule == NonFinite::kRefused && !std::isfinite(v)) throw InputError(at, quotedInput(text) + " is not a finite number");
  return v;
}

long long checkedInteger(std::string_view text, const SourceLoc& at, long long lo, long long hi) {
  long long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec == std::errc::invalid_argument || r.ptr != text.data() + text.size()) {
    throw InputError(at, quotedInput(text) + " is not an integer");
  }
  if (r.ec == std::errc::result_out_of_range || v < lo || v > hi) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on the chain of operator+.
    std::string message = quotedInput(text);
    message.append(" is out of range [").append(std::to_string(lo)).append(", ").append(std::to_string(hi)).append("]");
    throw InputError(at, message);
  }
  return v;
}

}  // namespace chutesim
