#pragma once
// Helpers shared by the scene reader tests: fixture paths, scratch directories, error capture.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/input_error.h"

namespace chutesim::test {

inline std::string sourcePath(const std::string& relative) { return std::string(CHUTESIM_SOURCE_DIR) + "/" + relative; }
inline std::string dataPath(const std::string& name) { return sourcePath("tests/scene/data/" + name); }

// Runs f and returns the InputError it throws, or nothing if it throws none.
template <class F>
std::optional<InputError> inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

// A fresh scratch directory under the system temp directory, removed at scope exit.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : m_path(std::filesystem::temp_directory_path() / ("chutesim_scene_" + name)) {
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (m_path / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path m_path;
};

}  // namespace chutesim::test
