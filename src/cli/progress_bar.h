#pragma once
// A progress bar with ETA on stderr, drawn only when stderr is a terminal (quiet in pipes, logs
// and CI).
#include <chrono>
#include <string>

namespace chutesim::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();  // ends the line if anything was drawn
  void update(int done, int total);
  void finish();  // ends the line now, before other output

 private:
  std::string m_label;
  bool m_enabled;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_start;
};

}  // namespace chutesim::cli
