#include "core/source_loc.h"

#include <string_view>

#include "core/input_error.h"

namespace chutesim {

std::string SourceLoc::str() const {
  std::string s;
  s.append(file.empty() ? std::string_view("<input>") : std::string_view(file));
  if (line > 0) s.append(":").append(std::to_string(line));
  if (!element.empty()) s.append(": <").append(element).append(">");
  return s;
}

InputError::InputError(const SourceLoc& loc, const std::string& message)
    : std::runtime_error(loc.str().append(": ").append(message)), m_loc(loc), m_message(message) {}

}  // namespace chutesim
