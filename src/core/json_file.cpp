#include "core/json_file.h"

#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/quoted_input.h"

namespace chutesim {
namespace {

// The line and column of byte `offset` of `text` (both 1-based), for a parse error's place.
SourceLoc placeOf(const std::string& text, std::size_t offset, const std::string& path) {
  SourceLoc loc = fileLocation(path, 1);
  loc.column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++loc.line;
      loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

[[noreturn]] void badField(const std::string& path, const std::string& key, const std::string& why) {
  throw InputError(fileLocation(path), "\"" + boundedInput(key) + "\" " + why);
}

}  // namespace

Json parseJsonText(const std::string& text, const std::string& path) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based: the byte at which the parser stopped. Its message quotes the input, so it
    // is bounded like every quoted input.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(placeOf(text, at, path), "not valid JSON: " + boundedInput(e.what(), 200));
  }
  if (!j.is_object()) throw InputError(fileLocation(path, 1), "not a JSON object");
  return j;
}

Json readJsonFile(const std::string& path, const std::string& what) {
  return parseJsonText(readInputFile(path, SourceLoc{}, what, kMaxJsonFileBytes), path);
}

const Json& jsonMember(const Json& object, const std::string& key, const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end()) badField(path, key, "is missing");
  return *it;
}

std::string jsonStringField(const Json& object, const std::string& key, const std::string& path) {
  const Json& v = jsonMember(object, key, path);
  if (!v.is_string()) badField(path, key, "should be a string");
  return v.get<std::string>();
}

std::uint64_t jsonUnsignedField(const Json& object, const std::string& key, const std::string& path,
                                std::uint64_t lo, std::uint64_t hi) {
  const Json& v = jsonMember(object, key, path);
  if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<long long>() < 0)) {
    badField(path, key, "should be a whole number >= 0");
  }
  const std::uint64_t u = v.get<std::uint64_t>();
  if (u < lo || u > hi) badField(path, key, "is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return u;
}

long long jsonIntegerField(const Json& object, const std::string& key, const std::string& path, long long lo,
                           long long hi) {
  const Json& v = jsonMember(object, key, path);
  if (!v.is_number_integer()) badField(path, key, "should be a whole number");
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) {
    badField(path, key, "is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  const long long n = v.get<long long>();
  if (n < lo || n > hi) badField(path, key, "is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

double jsonNumberField(const Json& object, const std::string& key, const std::string& path, bool null_is_nan) {
  const Json& v = jsonMember(object, key, path);
  if (null_is_nan && v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) badField(path, key, "should be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) badField(path, key, "should be a finite number");
  return d;
}

}  // namespace chutesim
