#pragma once
// Reading an input file (scene, table) safely: it must be a regular file (never a device, FIFO or
// directory, which could block or never end) no larger than a stated limit, so that no input can
// hang the reader or run the machine out of memory.
#include <cstddef>
#include <string>

#include "core/source_loc.h"

namespace chutesim {

constexpr std::size_t kMaxSceneFileBytes = std::size_t{8} << 20;   // 8 MiB of XML
constexpr std::size_t kMaxTableFileBytes = std::size_t{64} << 20;  // 64 MiB of CSV
constexpr std::size_t kMaxMeshFileBytes = std::size_t{256} << 20;  // 256 MiB of mesh

// Checks that `path` is a readable regular file of at most max_bytes; throws InputError at `where`
// (or at the file itself when `where` has no file) naming `what` and the limit.
void checkInputFile(const std::string& path, const SourceLoc& where, const std::string& what, std::size_t max_bytes);

// checkInputFile, then the whole content.
std::string readInputFile(const std::string& path, const SourceLoc& where, const std::string& what,
                          std::size_t max_bytes);

}  // namespace chutesim
