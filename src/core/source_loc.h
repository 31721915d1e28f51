#pragma once
// Where a value came from in the input, so that every input error can name file, line and element
// (DESIGN.md convention 2).
#include <string>

namespace chutesim {

struct SourceLoc {
  std::string file;     // path as given by the user (or as resolved from an include)
  int line = 0;         // 1-based line number, 0 when unknown
  std::string element;  // XML element name, or the CSV column / table name

  // "file:line: <element>" in the form editors and compilers use.
  std::string str() const;
};

}  // namespace chutesim
