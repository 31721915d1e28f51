#include "cli/output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "core/folder_lock.h"
#include "core/output_file.h"

namespace chutesim::cli {
namespace {

namespace fs = std::filesystem;

// What the tool writes into an output folder: files by name, folders by name or prefix.
bool toolOutput(const fs::directory_entry& e) {
  static const char* const kFiles[] = {"timeseries.csv", "events.csv", "summary.json", "contacts.csv", "oracle.csv",
                                       "snapshots.csv", "campaign.json", "cases.csv", "failures.csv", "report.md",
                                       "runs.csv", "grid.csv", "stress.json", "release_parameters.json", "sdr_parameters.txt"};
  const std::string name = e.path().filename().string();
  std::error_code ec;
  if (e.is_directory(ec) && !e.is_symlink(ec)) {
    return name == "plots" || name == "render" || name.rfind("case_", 0) == 0;
  }
  if (std::find(std::begin(kFiles), std::end(kFiles), name) != std::end(kFiles)) return true;
  const auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".partial") || (name.rfind("frame_", 0) == 0 && ends(".png"));
}

}  // namespace

void makeOutputFolder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) && !fs::is_directory(dir, ec)) throw FolderBusy(dir + " is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw FolderBusy("cannot make the folder " + dir + " (" + ec.message() + ")");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw FolderBusy("cannot write in the folder " + dir + " (" + std::strerror(errno) + ")");
  }
}

void claimOutputFolder(const std::string& dir, const std::string& command, FolderPolicy policy) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec)) || policy.resume) return makeOutputFolder(dir);
  if (!fs::is_directory(dir, ec)) throw FolderBusy(dir + " is not a folder");
  std::vector<fs::directory_entry> ours;
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == FolderLock::kFileName) continue;
    names.push_back(name + (e.is_directory(ec) ? "/" : ""));
    if (toolOutput(e)) ours.push_back(e);
  }
  if (ec) throw WriteError(dir, ec.message());
  if (names.empty()) return makeOutputFolder(dir);
  if (!policy.force) {
    std::sort(names.begin(), names.end());
    std::string shown;
    for (size_t i = 0; i < names.size() && i < 4; ++i) shown += (i ? ", " : "") + names[i];
    if (names.size() > 4) shown += ", ... (" + std::to_string(names.size()) + " entries)";
    throw FolderBusy(dir + " already holds outputs (" + shown + "): " + command +
                     " does not replace them; use another --out, or --force to clear the tool's files there" +
                     (command == "chutesim mc" || command == "chutesim stress" ? ", or --resume to continue" : ""));
  }
  for (const fs::directory_entry& e : ours) {
    fs::remove_all(e.path(), ec);  // a symbolic link is removed, never followed
    if (ec) throw WriteError(e.path().string(), ec.message());
  }
  makeOutputFolder(dir);
}

}  // namespace chutesim::cli
