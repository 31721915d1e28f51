#pragma once
// Progress of long work on stderr, in one of three manners:
//  - on a terminal, a bar redrawn in place with the count, the rate and the ETA; the line is ended
//    before anything else is printed, so the final summary stands on its own line;
//  - elsewhere (a pipe, a log, CI), one plain line each time the work passes another 10 % or 30 s
//    have gone by since the last line: "mc: 30/100 cases (30 %), 2.1 cases/s, ETA 33 s";
//  - with --quiet, nothing.
#include <chrono>
#include <string>

#include "cli/arguments.h"

namespace chutesim::cli {

class ProgressBar {
 public:
  // `unit` names what is counted, plural ("cases", "frames"). `quiet`: print nothing.
  ProgressBar(std::string label, std::string unit, bool quiet = false);
  ~ProgressBar();  // ends the line if anything was drawn
  void update(long done, long total);
  void finish();  // ends the line now, before other output

 private:
  std::string status(long done, long total, double elapsed) const;

  std::string m_label, m_unit;
  enum class Manner { kBar, kLines, kQuiet } m_manner;
  bool m_drawn = false;
  long m_last_decile = 0;      // lines: the last 10 % step written
  double m_last_line_s = 0.0;  // lines: when the last line was written
  std::chrono::steady_clock::time_point m_start;
};

// --quiet: no progress (the verbs of long work take it).
OptionDecl quietOption();

}  // namespace chutesim::cli
