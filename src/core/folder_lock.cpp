#include "core/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/output_file.h"

namespace chutesim {
namespace {

// The holder's line in a held lock file ("pid 1234, chutesim mc"), at most a line's worth.
std::string holder(int fd) {
  char text[128] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return "another process";
  std::string line(text, static_cast<size_t>(n));
  line = line.substr(0, line.find('\n'));
  for (char& c : line) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return line.empty() ? "another process" : line;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir, const std::string& command) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WriteError(dir, ec.message());
  const std::string path = (std::filesystem::path(dir) / kFileName).string();
  m_fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (m_fd < 0) throw WriteError(path, std::strerror(errno));
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string who = err == EWOULDBLOCK ? holder(m_fd) : std::string(std::strerror(err));
    ::close(m_fd);
    m_fd = -1;
    throw FolderBusy(dir + " is in use by " + who + " (one command per folder at a time)");
  }
  const std::string line = "pid " + std::to_string(::getpid()) + ", " + command + "\n";
  if (::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
    const int err = errno;
    ::close(m_fd);
    m_fd = -1;
    throw WriteError(path, std::strerror(err));
  }
}

FolderLock::~FolderLock() {
  if (m_fd >= 0) ::close(m_fd);  // releases the lock
}

}  // namespace chutesim
