#include "core/source_loc.h"

#include <string_view>

#include "core/input_error.h"
#include "core/quoted_input.h"

namespace chutesim {

std::string SourceLoc::str() const {
  std::string s;
  s.append(file.empty() ? std::string("<input>") : boundedInput(file, kQuotedPathChars));
  if (line > 0) s.append(":").append(std::to_string(line));
  if (line > 0 && column > 0) s.append(":").append(std::to_string(column));
  if (!element.empty()) s.append(": <").append(boundedInput(element)).append(">");
  return s;
}

SourceLoc fileLocation(const std::string& file, int line) {
  SourceLoc loc;
  loc.file = file;
  loc.line = line;
  return loc;
}

// The last guard on a message's length (each quoted input is bounded where it is quoted).
constexpr size_t kMaxMessageChars = 1000;

InputError::InputError(const SourceLoc& loc, const std::string& message)
    : std::runtime_error(boundedInput(loc.str().append(": ").append(message), kMaxMessageChars)),
      m_loc(loc),
      m_message(message) {}

}  // namespace chutesim
