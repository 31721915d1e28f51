#include "scene/scene_path.h"

#include <filesystem>

namespace chutesim {

std::string resolveScenePath(const std::string& file, const std::string& written) {
  namespace fs = std::filesystem;
  const fs::path p(written);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace chutesim
