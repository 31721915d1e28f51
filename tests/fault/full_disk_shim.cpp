// A full disk for the fault-injection tests (issue 13), loaded with LD_PRELOAD: once
// CHUTESIM_FAULT_WRITE_BYTES bytes have gone to regular files, the write that crosses the limit is
// cut short there and every later write to a regular file fails with ENOSPC, as on a disk that has
// filled. Pipes and terminals (the program's messages) are never touched. With
// CHUTESIM_FAULT_WRITE_NAME set, only files whose path ends with it count and fail (a disk that
// fills exactly at that file, whatever the sizes before it).
#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>

namespace {
std::atomic<long> g_written{0};

bool named(int fd, const char* suffix) {
  char link[64], path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return false;
  path[n] = '\0';
  const size_t len = std::strlen(suffix), have = static_cast<size_t>(n);
  return have >= len && std::strcmp(path + have - len, suffix) == 0;
}
}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t count) {
  using WriteFn = ssize_t (*)(int, const void*, size_t);
  static const WriteFn real_write = reinterpret_cast<WriteFn>(dlsym(RTLD_NEXT, "write"));
  const char* limit_text = std::getenv("CHUTESIM_FAULT_WRITE_BYTES");
  struct stat st;
  const char* name = std::getenv("CHUTESIM_FAULT_WRITE_NAME");
  if (limit_text != nullptr && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && (name == nullptr || named(fd, name))) {
    const long limit = std::atol(limit_text);
    const long before = g_written.fetch_add(static_cast<long>(count));
    if (before >= limit) {
      errno = ENOSPC;
      return -1;
    }
    if (before + static_cast<long>(count) > limit) return real_write(fd, buf, static_cast<size_t>(limit - before));
  }
  return real_write(fd, buf, count);
}
