#pragma once
// Streams recorded rows to a CSV file: `t_s,phase,<the other columns>`, one row per recorded step.
#include <string>

#include "core/output_file.h"
#include "sim/timeseries_sink.h"

namespace chutesim {

class CsvTimeseriesWriter : public TimeseriesSink {
 public:
  explicit CsvTimeseriesWriter(const std::string& path);  // throws WriteError if unwritable
  void columns(const std::vector<std::string>& names) override;
  void row(const std::vector<double>& values, std::string_view phase) override;
  long long rows() const { return m_rows; }
  void close() { m_out.close(); }  // throws WriteError

 private:
  OutputFile m_out;
  std::string m_line;
  long long m_rows = 0;
};

}  // namespace chutesim
