#include "core/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace chutesim {
namespace {

// Buffered bytes handed to the system at once.
constexpr size_t kBufferBytes = 1 << 16;

std::string systemReason(int err) { return std::strerror(err); }

}  // namespace

WriteError::WriteError(const std::string& path, const std::string& reason)
    : std::runtime_error("cannot write " + path + ": " + reason), m_path(path), m_reason(reason) {}

OutputFile::OutputFile(const std::string& path, Mode mode) : m_path(path) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::kAppend ? O_APPEND : O_TRUNC);
  m_fd = ::open(path.c_str(), flags, 0644);
  if (m_fd < 0) throw WriteError(path, systemReason(errno));
}

OutputFile::~OutputFile() {
  if (m_fd < 0) return;
  try {
    flush();
  } catch (const WriteError&) {  // unchecked by design: the checked path is close()
  }
  ::close(m_fd);
}

OutputFile& OutputFile::operator<<(std::string_view text) {
  write(text);
  return *this;
}

void OutputFile::write(std::string_view text) {
  if (m_fd < 0) throw WriteError(m_path, "written after close");
  m_buffer.append(text);
  if (m_buffer.size() >= kBufferBytes) flush();
}

void OutputFile::flush() {
  if (m_fd < 0) return;
  size_t done = 0;
  while (done < m_buffer.size()) {
    const ssize_t n = ::write(m_fd, m_buffer.data() + done, m_buffer.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      m_buffer.erase(0, done);
      throw WriteError(m_path, systemReason(err));
    }
    done += static_cast<size_t>(n);
  }
  m_buffer.clear();
}

void OutputFile::close() {
  if (m_fd < 0) return;
  flush();
  const int fd = m_fd;
  m_fd = -1;
  if (::close(fd) != 0) throw WriteError(m_path, systemReason(errno));
}

void writeAtomically(const std::string& path, std::string_view content) {
  const std::string temporary = path + ".partial";
  try {
    OutputFile out(temporary);
    out.write(content);
    out.close();
  } catch (const WriteError& e) {
    std::remove(temporary.c_str());
    throw WriteError(path, e.reason());
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temporary.c_str());
    throw WriteError(path, systemReason(err));
  }
}

}  // namespace chutesim
