#pragma once
// Reading back the CSV files chutesim writes (cases.csv, failures.csv, runs.csv, contacts.csv,
// events.csv), a line at a time, each field with its place: file, line and character column, so
// that a bad value is reported where it is (core/checked_number.h). Fields are split as the writers
// quote them: a field in double quotes may hold commas, and "" is a quote.
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "core/checked_number.h"
#include "core/source_loc.h"

namespace chutesim {

class CsvReader {
 public:
  // Opens `path`; InputError when it cannot be read (missing, a folder). `what` names the file in
  // that message ("cases file").
  CsvReader(const std::string& path, const std::string& what);

  // Advances to the next line; false at the end of the file.
  bool next();
  // The current line had no newline: the last line of a file whose writer was interrupted.
  bool torn() const { return m_torn; }
  long lineNumber() const { return m_line_number; }
  const std::string& line() const { return m_line; }
  const std::vector<std::string>& fields() const { return m_fields; }
  std::size_t size() const { return m_fields.size(); }

  // The current line as the header: later columnOf() calls look names up in it.
  void takeHeader();
  const std::vector<std::string>& header() const { return m_header; }
  // The index of the header's column `name`; InputError at the header line when there is none.
  std::size_t columnOf(const std::string& name) const;
  bool hasColumn(const std::string& name) const;

  // Field `i` of the current line (InputError when the line has fewer), and its place.
  const std::string& field(std::size_t i) const;
  SourceLoc at(std::size_t i) const;
  double number(std::size_t i, NonFinite rule = NonFinite::kRefused) const;
  long long integer(std::size_t i, long long lo, long long hi) const;

  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  std::ifstream m_in;
  std::string m_line;
  std::vector<std::string> m_fields;
  std::vector<std::size_t> m_columns;  // 1-based character column of each field
  std::vector<std::string> m_header;
  long m_line_number = 0;
  bool m_torn = false;
};

}  // namespace chutesim
