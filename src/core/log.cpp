#include "core/log.h"

#include <cstdio>

namespace chutesim {
namespace {

void stderrSink(const std::string& message) { std::fprintf(stderr, "chutesim: warning: %s\n", message.c_str()); }

std::atomic<WarningSink> g_sink{&stderrSink};

}  // namespace

void setWarningSink(WarningSink sink) { g_sink.store(sink ? sink : &stderrSink); }

void logWarning(const std::string& message) { g_sink.load()(message); }

}  // namespace chutesim
