#pragma once
// File paths written in scene files are relative to the file they are written in.
#include <string>

namespace chutesim {

// `written` (as in the XML) resolved against the directory of `file` (the file it was written in);
// absolute paths are kept. The result is lexically normalised, e.g. "scenes/base/../../assets/x".
std::string resolveScenePath(const std::string& file, const std::string& written);

}  // namespace chutesim
