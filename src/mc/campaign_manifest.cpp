#include "mc/campaign_manifest.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/json_string.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "sdr/strategy_names.h"

namespace chutesim::mc {
namespace {


std::string unquoted(const std::string& text, const std::string& path) {
  try {
    return jsonUnquoted(text);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

template <class T>
T number(const std::string& text, const std::string& path, const std::string& key) {
  T value{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) throw std::runtime_error(path + ": bad " + key + " '" + text + "'");
  return value;
}

}  // namespace

// One key per line, so that readManifest needs no general JSON parser.
std::string manifestJson(const CampaignManifest& m) {
  std::string strategies;
  for (size_t i = 0; i < m.strategies.size(); ++i) strategies += (i ? ", " : "") + jsonQuoted(m.strategies[i]);
  return "{\n  \"scene\": " + jsonQuoted(m.scene) + ",\n  \"seed\": " + std::to_string(m.seed) + ",\n  \"cases\": " +
         std::to_string(m.cases) + ",\n  \"strategies\": [" + strategies + "],\n  \"shard\": \"" +
         std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count) + "\",\n  \"oracle_grid_s\": " +
         formatNumber(m.oracle_grid_s) + "\n}\n";
}

void writeManifest(const CampaignManifest& m, const std::string& path) { writeAtomically(path, manifestJson(m)); }

CampaignManifest readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " (not a campaign folder?)");
  std::map<std::string, std::string> fields = jsonLineFields(in);
  for (const char* key : {"scene", "seed", "cases", "strategies", "shard", "oracle_grid_s"}) {
    if (!fields.count(key)) throw std::runtime_error(path + ": no \"" + key + "\"");
  }
  CampaignManifest m;
  m.scene = unquoted(fields["scene"], path);
  m.seed = number<std::uint64_t>(fields["seed"], path, "seed");
  m.cases = number<long>(fields["cases"], path, "cases");
  m.oracle_grid_s = number<double>(fields["oracle_grid_s"], path, "oracle_grid_s");
  const std::string shard = unquoted(fields["shard"], path);
  const size_t slash = shard.find('/');
  if (slash == std::string::npos) throw std::runtime_error(path + ": bad shard '" + shard + "'");
  m.shard_index = number<int>(shard.substr(0, slash), path, "shard");
  m.shard_count = number<int>(shard.substr(slash + 1), path, "shard");
  std::string list = fields["strategies"];
  if (list.size() < 2 || list.front() != '[' || list.back() != ']') throw std::runtime_error(path + ": bad strategies");
  std::stringstream items(list.substr(1, list.size() - 2));
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t a = item.find('"');
    const size_t b = item.rfind('"');
    if (a == std::string::npos || b == a) throw std::runtime_error(path + ": bad strategies");
    m.strategies.push_back(unquoted(item.substr(a, b - a + 1), path));
    if (!sdr::isStrategyName(m.strategies.back())) {
      throw std::runtime_error(path + ": unknown strategy " + quotedInput(m.strategies.back()));
    }
  }
  return m;
}

std::string manifestDifference(const CampaignManifest& a, const CampaignManifest& b, bool same_shard) {
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
    return s;
  };
  if (a.scene != b.scene) return "scene " + a.scene + " vs " + b.scene;
  if (a.seed != b.seed) return "seed " + std::to_string(a.seed) + " vs " + std::to_string(b.seed);
  if (a.cases != b.cases) return "cases " + std::to_string(a.cases) + " vs " + std::to_string(b.cases);
  if (a.strategies != b.strategies) return "strategies " + join(a.strategies) + " vs " + join(b.strategies);
  if (a.oracle_grid_s != b.oracle_grid_s) return "oracle grid " + formatNumber(a.oracle_grid_s) + " vs " + formatNumber(b.oracle_grid_s);
  if (same_shard && (a.shard_index != b.shard_index || a.shard_count != b.shard_count)) {
    return "shard " + std::to_string(a.shard_index) + "/" + std::to_string(a.shard_count) + " vs " +
           std::to_string(b.shard_index) + "/" + std::to_string(b.shard_count);
  }
  return "";
}

}  // namespace chutesim::mc
