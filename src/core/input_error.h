#pragma once
// The one error type for bad input: a message and the place it came from. The CLI prints
// what() as a single line and exits with kExitInputError.
#include <stdexcept>
#include <string>

#include "core/source_loc.h"

namespace chutesim {

constexpr int kExitInputError = 2;     // bad scene, table, asset or command line
constexpr int kExitNumericFault = 3;   // a case stopped on a numerical fault

class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& message);
  const SourceLoc& where() const { return m_loc; }
  const std::string& message() const { return m_message; }

 private:
  SourceLoc m_loc;
  std::string m_message;
};

}  // namespace chutesim
