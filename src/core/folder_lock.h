#pragma once
// One command per output folder (issue 13): an exclusive lock (flock) on DIR/.chutesim.lock, held
// for the life of the command that writes there (mc, stress, merge --out). A second command into
// a held folder is refused at once, naming the process that holds it; the lock goes with the
// process, however it ends (kill -9 included), so a stale lock file never blocks a later command.
#include <stdexcept>
#include <string>

namespace chutesim {

// The folder is held by another command. The CLI prints what() and exits 2.
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  // Creates `dir` if needed and takes its lock for `command` (e.g. "chutesim mc"); throws
  // FolderBusy if another process holds it, WriteError if the lock file cannot be made.
  FolderLock(const std::string& dir, const std::string& command);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  static constexpr const char* kFileName = ".chutesim.lock";

 private:
  int m_fd = -1;
};

}  // namespace chutesim
