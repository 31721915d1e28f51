// chutesim merge DIR... --out DIR [--cases N]

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "cli/arguments.h"
#include "cli/output_folder.h"
#include "cli/verbs.h"
#include "core/folder_lock.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "mc/campaign_files.h"
#include "mc/campaign_manifest.h"
#include "mc/campaign_summary.h"
#include "sdr/strategy_names.h"

namespace chutesim::cli {
namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

}  // namespace

int verbMerge(const Args& args) {
  const std::vector<OptionDecl> decls = {
      {"out", true, "folder of the merged campaign"},
      {"force", false, "clear the tool's earlier files in the output folder first (else such a folder is refused)"},
      {"cases", true, "cases the campaign should have (default: its campaign.json's)"},
      {"help", false, "this text"},
  };
  const Arguments a(args, decls);
  if (a.has("help")) {
    std::cout << "usage: chutesim merge DIR... --out DIR [--cases N] [--force]\n\n"
                 "Merges the cases.csv and failures.csv of campaign shards into one folder, sorted by case and\n"
                 "strategy, and writes its summary.json. The shards must be of one campaign (their campaign.json\n"
                 "agree but for the shard). Every (case, strategy) must be present exactly once: duplicates are\n"
                 "an error, and gaps are listed (exit code 1).\n\n"
              << optionsHelp(decls);
    return 0;
  }
  if (a.positional().empty()) throw UsageError{"needs at least one campaign DIR"};
  const auto out_dir = a.value("out");
  if (!out_dir) throw UsageError{"needs --out DIR"};
  namespace fs = std::filesystem;
  std::string header;
  std::vector<std::string> strategies;
  std::map<std::pair<long, std::string>, std::string> rows;
  std::vector<std::string> failure_rows;
  mc::CampaignManifest manifest;
  for (const std::string& dir : a.positional()) {
    const mc::CampaignManifest m = mc::readManifest((fs::path(dir) / "campaign.json").string());
    if (dir == a.positional().front()) manifest = m;
    const std::string differs = mc::manifestDifference(manifest, m, false);
    if (!differs.empty()) throw std::runtime_error(dir + " is of another campaign than " + a.positional().front() + " (" + differs + ")");
    const std::vector<std::string> c = lines((fs::path(dir) / "cases.csv").string());
    if (c.empty()) throw std::runtime_error(dir + "/cases.csv is empty");
    if (header.empty()) header = c[0];
    if (c[0] != header) throw std::runtime_error(dir + "/cases.csv: its header differs from the first shard's");
    const size_t width = mc::splitCsv(header).size();
    for (size_t i = 1; i < c.size(); ++i) {
      const std::vector<std::string> f = mc::splitCsv(c[i]);
      if (f.size() != width) continue;  // a row torn by an interrupted shard: a gap
      if (!sdr::isStrategyName(f.at(1))) {
        throw std::runtime_error(dir + "/cases.csv:" + std::to_string(i + 1) + ": unknown strategy " + quotedInput(f.at(1)));
      }
      const std::pair<long, std::string> key{std::stol(f.at(0)), f.at(1)};
      if (std::find(strategies.begin(), strategies.end(), key.second) == strategies.end()) strategies.push_back(key.second);
      if (!rows.emplace(key, c[i]).second) {
        throw std::runtime_error("case " + std::to_string(key.first) + " " + key.second + " appears twice (" + dir + ")");
      }
    }
    const std::string fpath = (fs::path(dir) / "failures.csv").string();
    if (fs::exists(fpath)) {
      const std::vector<std::string> f = lines(fpath);
      failure_rows.insert(failure_rows.end(), f.size() > 1 ? f.begin() + 1 : f.end(), f.end());
    }
  }
  long expected = static_cast<long>(a.boundedValue("cases", manifest.cases, 1, 10000000));
  for (const auto& [key, row] : rows) expected = std::max(expected, key.first + 1);
  manifest.cases = expected;
  manifest.shard_index = 0;
  manifest.shard_count = 1;
  std::vector<std::string> gaps;
  for (long k = 0; k < expected; ++k) {
    for (const std::string& s : strategies) {
      if (!rows.count({k, s})) gaps.push_back(std::to_string(k) + " " + s);
    }
  }
  const FolderLock lock(*out_dir, "chutesim merge");
  claimOutputFolder(*out_dir, "chutesim merge", {false, a.has("force")});
  mc::writeManifest(manifest, (fs::path(*out_dir) / "campaign.json").string());
  {
    std::string text = header + "\n";
    for (long k = 0; k < expected; ++k) {
      for (const std::string& s : strategies) {
        const auto it = rows.find({k, s});
        if (it != rows.end()) text += it->second + "\n";
      }
    }
    writeAtomically((fs::path(*out_dir) / "cases.csv").string(), text);
  }
  std::sort(failure_rows.begin(), failure_rows.end());
  {
    std::string text = std::string(mc::kFailuresHeader) + "\n";
    for (const std::string& f : failure_rows) text += f + "\n";
    writeAtomically((fs::path(*out_dir) / "failures.csv").string(), text);
  }
  const mc::CampaignSummary summary = mc::summarizeCases((fs::path(*out_dir) / "cases.csv").string());
  writeAtomically((fs::path(*out_dir) / "summary.json").string(), mc::summaryJson(summary));
  std::cout << "chutesim merge: " << a.positional().size() << " folders, " << rows.size() << " rows, " << expected
            << " cases x " << strategies.size() << " strategies\n";
  mc::printSummary(summary, std::cout);
  if (!gaps.empty()) {
    std::cerr << "chutesim merge: " << gaps.size() << " missing (case strategy):";
    for (size_t i = 0; i < std::min<size_t>(gaps.size(), 50); ++i) std::cerr << (i ? ", " : " ") << gaps[i];
    std::cerr << (gaps.size() > 50 ? ", ..." : "") << "\n";
    return 1;
  }
  return 0;
}

}  // namespace chutesim::cli
