#pragma once
// JSON that chutesim reads back (campaign.json, stress.json, a run's summary.json) goes through a
// real parser, nlohmann::json (issue 13), never a line scanner. A file that does not parse is an
// InputError at its line and column; a missing or mistyped field names the file and the key. Every
// number taken from such a file is range-checked before it is used.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace chutesim {

using Json = nlohmann::json;

constexpr std::size_t kMaxJsonFileBytes = std::size_t{16} << 20;  // campaign.json and friends are small

// Parses the file `path` (a regular file of at most kMaxJsonFileBytes); `what` names it in messages
// ("campaign file"). The top level must be an object.
Json readJsonFile(const std::string& path, const std::string& what);
// The same from text standing for the file `path`.
Json parseJsonText(const std::string& text, const std::string& path);

// Typed fields of a JSON object read from `path`; each throws InputError naming the file and key.
const Json& jsonMember(const Json& object, const std::string& key, const std::string& path);
std::string jsonStringField(const Json& object, const std::string& key, const std::string& path);
std::uint64_t jsonUnsignedField(const Json& object, const std::string& key, const std::string& path,
                                std::uint64_t lo, std::uint64_t hi);
long long jsonIntegerField(const Json& object, const std::string& key, const std::string& path, long long lo,
                           long long hi);
// A finite number; or a null, read as NaN, when `null_is_nan` (values a writer leaves unset).
double jsonNumberField(const Json& object, const std::string& key, const std::string& path, bool null_is_nan = false);

}  // namespace chutesim
