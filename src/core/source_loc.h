#pragma once
// Where a value came from in the input, so that every input error can name file, line and element
// (DESIGN.md convention 2).
#include <string>

namespace chutesim {

struct SourceLoc {
  std::string file;     // path as given by the user (or as resolved from an include)
  int line = 0;         // 1-based line number, 0 when unknown
  std::string element;  // XML element name, or the CSV column / table name
  int column = 0;       // 1-based character column in the line, 0 when unknown (files read back)

  // "file:line:column: <element>" in the form editors and compilers use.
  std::string str() const;
};

// The place of a whole file, or of one of its lines (a file read back, which has no elements).
SourceLoc fileLocation(const std::string& file, int line = 0);

}  // namespace chutesim
