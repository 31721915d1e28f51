#include "core/input_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/input_error.h"

namespace chutesim {

void checkInputFile(const std::string& path, const SourceLoc& where, const std::string& what, std::size_t max_bytes) {
  const SourceLoc at = where.file.empty() ? SourceLoc{path, 0, ""} : where;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(at, "cannot read " + what + " '" + path + "' (missing or unreadable)");
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(at, what + " '" + path + "' is not a regular file");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(at, "cannot read " + what + " '" + path + "'");
  if (size > max_bytes) {
    throw InputError(at, what + " '" + path + "' is " + std::to_string(size) + " bytes, above the limit of " +
                             std::to_string(max_bytes) + " bytes");
  }
}

std::string readInputFile(const std::string& path, const SourceLoc& where, const std::string& what,
                          std::size_t max_bytes) {
  checkInputFile(path, where, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where.file.empty() ? SourceLoc{path, 0, ""} : where, "cannot open " + what + " '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad() || text.size() > max_bytes) {
    throw InputError(where.file.empty() ? SourceLoc{path, 0, ""} : where, "cannot read " + what + " '" + path + "'");
  }
  return text;
}

}  // namespace chutesim
