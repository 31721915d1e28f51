// Locating the shipped data at run time (data_folder.h).
#include "cli/data_folder.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace chutesim::cli {
namespace {

namespace fs = std::filesystem;

// A folder holds the shipped data when it has the scenes and the assets.
bool holdsData(const fs::path& folder) {
  std::error_code ec;
  return fs::is_directory(folder / "scenes", ec) && fs::is_directory(folder / "assets", ec);
}

// The folder of the running executable (Linux: /proc/self/exe), empty when unknown.
fs::path executableFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

DataFolder locateDataFolder() {
  DataFolder d;
  if (const char* env = std::getenv("CHUTESIM_DATA_DIR"); env != nullptr && *env != '\0') {
    d.path = env;
    d.origin = "CHUTESIM_DATA_DIR";
    return d;
  }
  const fs::path exe = executableFolder();
  if (exe.empty()) {
    d.searched = "the executable's folder (unknown: /proc/self/exe unreadable)";
    return d;
  }
  const fs::path installed = (exe / ".." / "share" / "chutesim").lexically_normal();
  const fs::path build_tree = exe / "share" / "chutesim";
  d.searched = installed.string() + " and " + build_tree.string();
  if (holdsData(installed)) {
    d.path = installed.string();
    d.origin = "installed";
  } else if (holdsData(build_tree)) {
    d.path = build_tree.string();
    d.origin = "build tree";
  }
  return d;
}

std::string dataPath(const std::string& relative) {
  const DataFolder d = locateDataFolder();
  if (d.path.empty()) {
    throw std::runtime_error("no chutesim data folder (scenes/, assets/, tools/) in " + d.searched +
                             "; set CHUTESIM_DATA_DIR to it");
  }
  return (fs::path(d.path) / relative).string();
}

}  // namespace chutesim::cli
