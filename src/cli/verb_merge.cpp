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
#include "core/csv_reader.h"
#include "core/folder_lock.h"
#include "core/input_error.h"
#include "core/number_format.h"
#include "core/output_file.h"
#include "core/quoted_input.h"
#include "mc/campaign_files.h"
#include "mc/campaign_manifest.h"
#include "mc/campaign_summary.h"
#include "chutesim/sdr/strategy_names.h"

namespace chutesim::cli {

const VerbSpec kMergeVerb{
    "merge", "merge the folders of campaign shards, checking every case is there once",
    "DIR", Operands::kOneOrMore,
    {
        {"out", "DIR", "folder of the merged campaign", false, true},
        {"cases", "N", "cases the campaign should have (default: its campaign.json's)"},
        forceOption(),
    },
    "Merges the cases.csv and failures.csv of campaign shards (the DIRs) into one folder, sorted by\n"
    "case and strategy, and writes its summary.json. The shards must be of one campaign (their\n"
    "campaign.json agree but for the shard). Every (case, strategy) must be present exactly once:\n"
    "duplicates are an error, and gaps are listed (exit code 1).\n",
    {},
    {"chutesim merge out/df/shard_0 out/df/shard_1 --out out/df/merged"}};

int verbMerge(const Arguments& a) {
  const auto out_dir = a.value("out");  // required (kSpec)
  namespace fs = std::filesystem;
  std::string header;
  std::map<std::pair<long, std::string>, std::string> rows;
  std::vector<std::string> failure_rows;
  mc::CampaignManifest manifest;
  // Up front: each shard once, and the output none of them (--force would clear a shard).
  for (size_t i = 0; i < a.positional().size(); ++i) {
    const std::string& dir = a.positional()[i];
    std::error_code ec;
    if (fs::equivalent(dir, *out_dir, ec)) throw UsageError{"--out " + *out_dir + " is one of the shards"};
    for (size_t j = 0; j < i; ++j) {
      if (dir == a.positional()[j] || fs::equivalent(dir, a.positional()[j], ec)) {
        throw UsageError{"the shard " + dir + " is given twice"};
      }
    }
  }
  for (const std::string& dir : a.positional()) {
    const mc::CampaignManifest m = mc::readManifest((fs::path(dir) / "campaign.json").string());
    if (dir == a.positional().front()) manifest = m;
    const std::string differs = mc::manifestDifference(manifest, m, false);
    if (!differs.empty()) throw std::runtime_error(dir + " is of another campaign than " + a.positional().front() + " (" + differs + ")");
    CsvReader in((fs::path(dir) / "cases.csv").string(), "cases file");
    if (!in.next()) throw std::runtime_error(dir + "/cases.csv is empty");
    if (header.empty()) header = in.line();
    if (in.line() != header) throw std::runtime_error(dir + "/cases.csv: its header differs from the first shard's");
    in.takeHeader();
    while (in.next()) {
      if (in.torn()) break;  // a row torn by an interrupted shard: a gap
      if (in.size() != in.header().size()) {
        throw InputError(fileLocation(in.path(), static_cast<int>(in.lineNumber())),
                         std::to_string(in.size()) + " fields, the header has " + std::to_string(in.header().size()));
      }
      // The case index is bounded by the campaign before it keys anything (a crafted 999999999999
      // once sized the list of gaps).
      const long case_index = static_cast<long>(in.integer(0, 0, m.cases - 1));
      mc::checkShardRow(in, case_index, m.shard_index, m.shard_count);
      const std::string& strategy = in.field(1);
      if (!sdr::isStrategyName(strategy)) throw InputError(in.at(1), "unknown strategy " + quotedInput(strategy));
      if (std::find(m.strategies.begin(), m.strategies.end(), strategy) == m.strategies.end()) {
        throw InputError(in.at(1), "strategy " + quotedInput(strategy) + " is not of this campaign");
      }
      if (!rows.emplace(std::make_pair(case_index, strategy), in.line()).second) {
        throw InputError(in.at(0), "case " + std::to_string(case_index) + " " + strategy + " appears twice");
      }
    }
    const std::string fpath = (fs::path(dir) / "failures.csv").string();
    if (fs::exists(fpath)) {
      CsvReader f(fpath, "failures file");
      f.next();  // the header
      while (f.next()) {
        if (f.torn()) break;
        mc::checkShardRow(f, f.integer(0, 0, m.cases - 1), m.shard_index, m.shard_count);
        if (!sdr::isStrategyName(f.field(1))) throw InputError(f.at(1), "unknown strategy " + quotedInput(f.field(1)));
        failure_rows.push_back(f.line());
      }
    }
  }
  const std::vector<std::string>& strategies = manifest.strategies;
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
  makeOutputFolder(*out_dir);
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
            << " cases x " << counted(static_cast<long long>(strategies.size()), "strategy", "strategies") << "\n";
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
