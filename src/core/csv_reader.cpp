#include "core/csv_reader.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/quoted_input.h"

namespace chutesim {
namespace {

// The fields of `line`, and where each starts (1-based), for CsvReader's places.
std::vector<std::string> split(const std::string& line, std::vector<std::size_t>* columns) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  columns->assign(1, 1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
      columns->push_back(i + 2);
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

}  // namespace

CsvReader::CsvReader(const std::string& path, const std::string& what) : m_path(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(fileLocation(path), what + " is a folder");
  m_in.open(path, std::ios::binary);
  if (!m_in) throw InputError(fileLocation(path), "cannot read the " + what + " (missing or unreadable)");
}

bool CsvReader::next() {
  if (!std::getline(m_in, m_line)) return false;
  m_torn = m_in.eof();  // getline stopped at the end, not at a newline
  ++m_line_number;
  m_fields = split(m_line, &m_columns);
  return true;
}

void CsvReader::takeHeader() { m_header = m_fields; }

bool CsvReader::hasColumn(const std::string& name) const {
  for (const std::string& h : m_header) {
    if (h == name) return true;
  }
  return false;
}

std::size_t CsvReader::columnOf(const std::string& name) const {
  for (std::size_t i = 0; i < m_header.size(); ++i) {
    if (m_header[i] == name) return i;
  }
  throw InputError(fileLocation(m_path, 1), "no column " + quotedInput(name));
}

SourceLoc CsvReader::at(std::size_t i) const {
  SourceLoc loc = fileLocation(m_path, static_cast<int>(m_line_number));
  if (i < m_columns.size()) loc.column = static_cast<int>(m_columns[i]);
  loc.element = i < m_header.size() ? m_header[i] : "field " + std::to_string(i + 1);
  return loc;
}

const std::string& CsvReader::field(std::size_t i) const {
  if (i >= m_fields.size()) {
    throw InputError(at(i), "the line has " + std::to_string(m_fields.size()) + " fields, not " + std::to_string(i + 1));
  }
  return m_fields[i];
}

double CsvReader::number(std::size_t i, NonFinite rule) const { return checkedNumber(field(i), at(i), rule); }

long long CsvReader::integer(std::size_t i, long long lo, long long hi) const {
  return checkedInteger(field(i), at(i), lo, hi);
}

}  // namespace chutesim
