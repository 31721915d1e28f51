#pragma once
// Warnings from the library: one line each, through a replaceable sink (stderr by default). The
// strict test main installs a sink that fails the running test unless it expects the warning.
#include <atomic>
#include <string>

namespace chutesim {

using WarningSink = void (*)(const std::string& message);

// Installs a sink (nullptr restores the default, which prints "chutesim: warning: ..." to stderr).
void setWarningSink(WarningSink sink);
void logWarning(const std::string& message);

// Logs its warning the first time only; copyable so that read-only models holding one stay
// copyable, and safe when several cases share the model across threads.
class WarnOnce {
 public:
  WarnOnce() = default;
  WarnOnce(const WarnOnce&) {}
  WarnOnce& operator=(const WarnOnce&) { return *this; }
  void operator()(const std::string& message) const {
    if (!m_done.exchange(true, std::memory_order_relaxed)) logWarning(message);
  }

 private:
  mutable std::atomic<bool> m_done{false};
};

}  // namespace chutesim
