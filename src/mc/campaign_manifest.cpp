#include "mc/campaign_manifest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/input_error.h"
#include "core/json_file.h"
#include "core/json_string.h"
#include "core/number_format.h"
#include "chutesim/version.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "core/sha256.h"
#include "scene/scene_digest.h"
#include "chutesim/sdr/strategy_names.h"

namespace chutesim::mc {
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}

std::string shardText(const CampaignManifest& m) {
  return std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count);
}

bool isHexDigest(const std::string& s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// "K/N" with 0 <= K < N <= kMaxCampaignCases.
void readShard(const std::string& text, const std::string& path, CampaignManifest& m) {
  const size_t slash = text.find('/');
  const auto whole = [&](const std::string& part, int& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && r.ec == std::errc() && r.ptr == part.data() + part.size();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), m.shard_index) ||
      !whole(text.substr(slash + 1), m.shard_count) || m.shard_count < 1 || m.shard_count > kMaxCampaignCases ||
      m.shard_index < 0 || m.shard_index >= m.shard_count) {
    throw InputError(fileLocation(path), "\"shard\" should be K/N with 0 <= K < N, not " + quotedInput(text));
  }
}

}  // namespace

std::string programVersion() { return std::string("chutesim ") + CHUTESIM_VERSION; }

CampaignManifest campaignManifest(const ScenarioSpec& nominal, std::uint64_t seed, long cases,
                                  const std::vector<std::string>& strategies, int shard_index, int shard_count,
                                  double oracle_grid_s) {
  CampaignManifest m;
  m.program = programVersion();
  m.scene = std::filesystem::absolute(nominal.path).lexically_normal().string();
  m.inputs = sceneInputDigests(nominal);
  std::sort(m.inputs.begin(), m.inputs.end());  // by name: the order the JSON object reads back in
  m.seed = seed;
  m.cases = cases;
  m.strategies = strategies;
  m.shard_index = shard_index;
  m.shard_count = shard_count;
  m.oracle_grid_s = oracle_grid_s;
  return m;
}

std::string campaignDigest(const CampaignManifest& m) {
  // One line per item, each value escaped as a JSON string: no two manifests share a text.
  std::string text = "program " + jsonQuoted(m.program) + "\n";
  for (const auto& [what, digest] : m.inputs) text += "input " + jsonQuoted(what) + " " + jsonQuoted(digest) + "\n";
  text += "seed " + std::to_string(m.seed) + "\ncases " + std::to_string(m.cases) + "\n";
  for (const std::string& s : m.strategies) text += "strategy " + jsonQuoted(s) + "\n";
  text += "oracle_grid_s " + formatNumber(m.oracle_grid_s) + "\n";
  return sha256Hex(text);
}

std::string manifestJson(const CampaignManifest& m) {
  std::string strategies, inputs;
  for (size_t i = 0; i < m.strategies.size(); ++i) strategies += (i ? ", " : "") + jsonQuoted(m.strategies[i]);
  for (size_t i = 0; i < m.inputs.size(); ++i) {
    inputs += std::string(i ? ",\n" : "\n") + "    " + jsonQuoted(m.inputs[i].first) + ": " + jsonQuoted(m.inputs[i].second);
  }
  return "{\n  \"program\": " + jsonQuoted(m.program) + ",\n  \"digest\": " + jsonQuoted(campaignDigest(m)) +
         ",\n  \"scene\": " + jsonQuoted(m.scene) + ",\n  \"inputs\": {" + inputs + "\n  },\n  \"seed\": " +
         std::to_string(m.seed) + ",\n  \"cases\": " + std::to_string(m.cases) + ",\n  \"strategies\": [" + strategies +
         "],\n  \"shard\": " + jsonQuoted(shardText(m)) + ",\n  \"oracle_grid_s\": " + jsonNumber(m.oracle_grid_s) +
         "\n}\n";
}

void writeManifest(const CampaignManifest& m, const std::string& path) { writeAtomically(path, manifestJson(m)); }

CampaignManifest readManifest(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(fileLocation(path), "missing (not a campaign folder?)");
  const Json j = readJsonFile(path, "campaign file");
  if (!j.contains("digest")) {
    throw InputError(fileLocation(path), "no \"digest\": written by a chutesim before campaigns had one; fly it again");
  }
  CampaignManifest m;
  m.program = jsonStringField(j, "program", path);
  m.scene = jsonStringField(j, "scene", path);
  const Json& inputs = jsonMember(j, "inputs", path);
  if (!inputs.is_object() || inputs.empty()) throw InputError(fileLocation(path), "\"inputs\" should be an object of digests");
  // nlohmann::json keeps an object's keys in name order, the order campaignManifest() sorts them in.
  for (const auto& [what, digest] : inputs.items()) {
    if (!digest.is_string() || !isHexDigest(digest.get<std::string>())) {
      throw InputError(fileLocation(path), "\"inputs\": " + quotedInput(what) + " is not a SHA-256 digest");
    }
    m.inputs.emplace_back(what, digest.get<std::string>());
  }
  m.seed = jsonUnsignedField(j, "seed", path, 0, std::numeric_limits<std::uint64_t>::max());
  m.cases = static_cast<long>(jsonIntegerField(j, "cases", path, 1, kMaxCampaignCases));
  m.oracle_grid_s = jsonNumberField(j, "oracle_grid_s", path);
  if (!(m.oracle_grid_s > 0)) throw InputError(fileLocation(path), "\"oracle_grid_s\" should be > 0");
  readShard(jsonStringField(j, "shard", path), path, m);
  const Json& list = jsonMember(j, "strategies", path);
  if (!list.is_array() || list.empty()) throw InputError(fileLocation(path), "\"strategies\" should be a list of names");
  for (const Json& s : list) {
    if (!s.is_string() || !sdr::isStrategyName(s.get<std::string>())) {
      // A value that is no string is named by its type: dump() of a crafted deep value would recurse.
      throw InputError(fileLocation(path), s.is_string() ? "unknown strategy " + quotedInput(s.get<std::string>())
                                                          : std::string("a strategy that is a JSON ") + s.type_name());
    }
    m.strategies.push_back(s.get<std::string>());
  }
  if (jsonStringField(j, "digest", path) != campaignDigest(m)) {
    throw InputError(fileLocation(path), "the digest does not match the fields (edited by hand?)");
  }
  return m;
}

std::string manifestDifference(const CampaignManifest& a, const CampaignManifest& b, bool same_shard) {
  if (a.seed != b.seed) return "seed " + std::to_string(a.seed) + " vs " + std::to_string(b.seed);
  if (a.cases != b.cases) return "cases " + std::to_string(a.cases) + " vs " + std::to_string(b.cases);
  if (a.strategies != b.strategies) return "strategies " + joined(a.strategies) + " vs " + joined(b.strategies);
  if (a.oracle_grid_s != b.oracle_grid_s) return "oracle grid " + formatNumber(a.oracle_grid_s) + " vs " + formatNumber(b.oracle_grid_s);
  // Names and versions read from a file are quoted bounded (core/quoted_input.h).
  if (a.program != b.program) return "program " + quotedInput(a.program) + " vs " + quotedInput(b.program);
  for (const auto& [what, digest] : a.inputs) {
    std::string other;
    for (const auto& [w, d] : b.inputs) {
      if (w == what) other = d;
    }
    if (other.empty()) return "one has no " + boundedInput(what);
    if (other != digest) {
      return "the content of the " + boundedInput(what) + " differs: " + digest.substr(0, 12) + " vs " + other.substr(0, 12) +
             (what == "scene" ? " (the scene or a file it includes was edited?)" : " (the file was edited?)");
    }
  }
  if (a.inputs.size() != b.inputs.size()) return "one reads an input the other does not";
  if (same_shard && (a.shard_index != b.shard_index || a.shard_count != b.shard_count)) {
    return "shard " + shardText(a) + " vs " + shardText(b);
  }
  return "";
}

}  // namespace chutesim::mc
