#include "sim/csv_timeseries_writer.h"

#include <cmath>
#include <stdexcept>

#include "core/number_format.h"

namespace chutesim {

CsvTimeseriesWriter::CsvTimeseriesWriter(const std::string& path) : m_out(path) {}

void CsvTimeseriesWriter::columns(const std::vector<std::string>& names) {
  m_line.clear();
  for (size_t i = 0; i < names.size(); ++i) {
    if (i == 1) m_line += "phase,";
    m_line += names[i];
    m_line += i + 1 < names.size() ? ',' : '\n';
  }
  m_out << m_line;
}

void CsvTimeseriesWriter::row(const std::vector<double>& values, std::string_view phase) {
  m_line.clear();
  for (size_t i = 0; i < values.size(); ++i) {
    if (i == 1) {
      m_line += phase;
      m_line += ',';
    }
    // NaN: no value at this row (telemetry not yet computed): an empty cell (docs/command-line.md).
    if (!std::isnan(values[i])) appendNumber(m_line, values[i]);
    m_line += i + 1 < values.size() ? ',' : '\n';
  }
  m_out << m_line;
  ++m_rows;
}

}  // namespace chutesim
