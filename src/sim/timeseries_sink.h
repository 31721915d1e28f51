#pragma once
// Where recorded rows go. The simulation names its columns once, then hands rows at the recording
// rate; a writer streams them to CSV so a long run never holds its history in memory.
#include <string>
#include <string_view>
#include <vector>

namespace chutesim {

class TimeseriesSink {
 public:
  virtual ~TimeseriesSink() = default;
  virtual void columns(const std::vector<std::string>& names) = 0;  // units in the names
  virtual void row(const std::vector<double>& values, std::string_view phase) = 0;
};

}  // namespace chutesim
