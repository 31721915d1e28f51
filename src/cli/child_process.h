#pragma once
// External programs (python3 for plots, ffmpeg for video) are started from an argument vector,
// never through a shell, so no path in a scene file or on the command line can run a command.
#include <string>
#include <vector>

namespace chutesim::cli {

// Starts argv[0] (looked up on PATH) with the arguments as given, waits for it and returns its exit
// code. Throws std::runtime_error when it cannot be started or is killed by a signal.
int runProgram(const std::vector<std::string>& argv);

// The interpreter for the plot scripts: Debian's, which has Debian's matplotlib and scipy (a
// python3 earlier on PATH, such as a virtual environment, may not); CHUTESIM_PYTHON overrides.
std::string plotPython();

}  // namespace chutesim::cli
