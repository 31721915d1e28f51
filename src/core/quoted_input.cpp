#include "core/quoted_input.h"

#include <cstdio>

namespace chutesim {
namespace {

// The first `limit` characters, escaped; `cut` says whether any were left out.
std::string escapedHead(std::string_view text, size_t limit, bool* cut) {
  std::string out;
  const size_t n = text.size() < limit ? text.size() : limit;
  for (size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c > 0x7e || c == '\\') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  *cut = n < text.size();
  return out;
}

}  // namespace

std::string boundedInput(std::string_view text, size_t limit) {
  bool cut = false;
  std::string out = escapedHead(text, limit, &cut);
  if (cut) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string quotedInput(std::string_view text, size_t limit) {
  // Appended piecewise: GCC 12 gives a false -Wrestrict on "'" + std::string.
  bool cut = false;
  std::string out(1, '\'');
  out.append(escapedHead(text, limit, &cut));
  if (cut) return out.append("...' (").append(std::to_string(text.size())).append(" bytes)");
  return out.append(1, '\'');
}

}  // namespace chutesim
