#pragma once
// The folder of the shipped data: scenes/, assets/ (tables, the capsule mesh) and tools/ (the plot
// scripts). Found at run time, never compiled in, so an installed prefix can be moved:
//   1. CHUTESIM_DATA_DIR, when set and not empty;
//   2. <folder of the executable>/../share/chutesim, an installed prefix (bin/chutesim beside
//      share/chutesim/, wherever the prefix now is);
//   3. <folder of the executable>/share/chutesim, the build tree (CMake links it to the sources).
#include <string>

namespace chutesim::cli {

struct DataFolder {
  std::string path;      // empty: not found
  std::string origin;    // "CHUTESIM_DATA_DIR", "installed" or "build tree"
  std::string searched;  // where it was looked for, for the error when it is not found
};

DataFolder locateDataFolder();

// `relative` inside the data folder (e.g. "tools/plot_campaign.py"). Throws std::runtime_error,
// one line naming what was searched and the variable to set, when there is no data folder.
std::string dataPath(const std::string& relative);

}  // namespace chutesim::cli
