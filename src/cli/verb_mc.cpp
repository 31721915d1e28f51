// chutesim mc SCENE --cases N [--strategies LIST] [--threads T] [--out DIR] [--shard K/N] [--resume] [--seed S]
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli/arguments.h"
#include "cli/output_folder.h"
#include "cli/render_job.h"
#include "cli/progress_bar.h"
#include "cli/verbs.h"
#include "core/folder_lock.h"
#include "core/log.h"
#include "core/output_file.h"
#include "mc/campaign.h"
#include "mc/campaign_files.h"
#include "mc/campaign_summary.h"
#include "mc/dispersion.h"
#include "core/number_format.h"
#include "sim/model.h"
#include "scene/scenario_reader.h"

namespace chutesim::cli {
namespace {

std::vector<std::string> strategyList(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& s : commaList(text)) {
    requireStrategyName(s, "--strategies");
    for (const std::string& seen : out) {
      if (seen == s) throw UsageError{"--strategies: '" + s + "' twice"};
    }
    out.push_back(s);
  }
  return out;
}

// "K/N" with 0 <= K < N.
void shard(const std::string& text, int* k, int* n) {
  const size_t slash = text.find('/');
  const auto parse = [&](const std::string& s, int* out) {
    const auto res = std::from_chars(s.data(), s.data() + s.size(), *out);
    return res.ec == std::errc() && res.ptr == s.data() + s.size() && !s.empty();
  };
  if (slash == std::string::npos || !parse(text.substr(0, slash), k) || !parse(text.substr(slash + 1), n) || *n < 1 ||
      *k < 0 || *k >= *n) {
    throw UsageError{"--shard wants K/N with 0 <= K < N, got '" + text + "'"};
  }
}



}  // namespace

const VerbSpec kMcVerb{
    "mc", "fly a Monte Carlo campaign: dispersed cases x strategies, paired",
    "SCENE", Operands::kOne,
    {
        {"cases", "N", "number of dispersed cases (all shards together)", false, true},
        {"strategies", "LIST", "comma-separated: time,baseline,modified,predictor[,oracle] (default: the first four)"},
        threadsOption(),
        {"out", "DIR", "campaign folder (default out/mc): cases.csv, failures.csv, summary.json"},
        {"shard", "K/N", "fly only the cases with index mod N == K (0-based), for clusters"},
        {"resume", "", "keep the finished rows of an interrupted run in --out and fly the rest"},
        forceOption(), quietOption(),
        {"seed", "S", "campaign seed (default 1): case k's dispersions are drawn from (seed, k, path)"},
        {"render-worst", "K", "then render the K rows of lowest min total AoA to DIR/render/case_N_<strategy>.mp4"},
    },
    "Flies N dispersed cases of SCENE (its <dispersion> elements), each by every strategy on the\n"
    "same dispersed case. Rows are appended to DIR/cases.csv as they finish; failed cases go to\n"
    "DIR/failures.csv and the campaign goes on; DIR/summary.json and the printed table give, per\n"
    "strategy, the count below 90 deg total AoA with its exact 95 % interval, percentiles, attitude\n"
    "at bag extraction, and paired exact McNemar tests; for a scene with <sequence end=\"splashdown\">\n"
    "also the landing speed percentiles and the landing point's mean, covariance and 3-sigma\n"
    "ellipse. Merge shards with chutesim merge.\n",
    {},
    {"chutesim mc scenes/campaigns/drogue_failure.xml --cases 100 --out out/df",
     "chutesim mc scenes/campaigns/most_undamped.xml --cases 3000 --strategies baseline,predictor,robust --out out/mu --render-worst 3",
     "chutesim mc scenes/campaigns/drogue_failure.xml --cases 3000 --shard 0/8 --out out/df/shard_0"}};

int verbMc(const Arguments& a) {
  mc::CampaignOptions o;
  o.cases = static_cast<long>(a.boundedValue("cases", 0, 1, 10000000));
  if (const auto s = a.value("strategies")) o.strategies = strategyList(*s);
  o.threads = static_cast<int>(a.boundedValue("threads", std::clamp(std::thread::hardware_concurrency(), 1u, 256u), 1, 256));
  o.out_dir = a.value("out").value_or("out/mc");
  if (const auto s = a.value("shard")) shard(*s, &o.shard_index, &o.shard_count);
  o.resume = a.has("resume");
  o.seed = a.unsignedValue("seed", 1);
  // Every option is read before the first case flies (an error after the campaign wastes it).
  const long worst = static_cast<long>(a.boundedValue("render-worst", 0, 0, 1000));
  const ScenarioSpec scene = readScenario(a.positional()[0]);
  if (o.resume && a.has("force")) throw UsageError{"--resume continues a folder, --force clears it: not both"};
  if (worst > 0 && scene.vehicle.mesh.empty()) {
    throw UsageError{"--render-worst draws the capsule's <mesh>, and the scene's vehicle has none"};
  }
  if (scene.dispersions.empty()) {
    logWarning(a.positional()[0] + " has no <dispersion>: every case flies the same nominal scene (only the "
               "turbulence's random streams differ between cases)");
  }
  makeOutputFolder(o.out_dir);  // a folder no file can go to is refused before the lock and the work
  const FolderLock lock(o.out_dir, "chutesim mc");
  claimOutputFolder(o.out_dir, "chutesim mc", {o.resume, a.has("force")});

  ProgressBar bar("mc", "rows", a.has("quiet"));  // one row per (case, strategy)
  const mc::CampaignReport report = mc::runCampaign(scene, o, [&bar](long done, long total) {
    bar.update(done, total);
  });
  bar.finish();
  const std::filesystem::path out(o.out_dir);
  const mc::CampaignSummary summary = mc::summarizeCases((out / "cases.csv").string());
  writeAtomically((out / "summary.json").string(), mc::summaryJson(summary));
  std::cout << "chutesim mc: " << a.positional()[0] << "  shard " << o.shard_index << "/" << o.shard_count << ", "
            << counted(report.cases_in_shard, "case") << " x " << counted(static_cast<long long>(o.strategies.size()), "strategy", "strategies")
            << "; " << counted(report.rows_written, "row") << " flown, " << report.rows_resumed << " resumed, "
            << report.failures << " failed\n";
  mc::printSummary(summary, std::cout);

  // The worst rows (lowest min total AoA, the oracle aside), each flown again as the campaign flew it
  // and rendered with the chase camera.
  if (worst > 0) {
    std::vector<mc::CaseMin> rows;
    for (const mc::CaseMin& m : mc::completedMins((out / "cases.csv").string())) {
      if (m.strategy != "oracle") rows.push_back(m);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const mc::CaseMin& x, const mc::CaseMin& y) {
      return x.min_alpha_total_deg < y.min_alpha_total_deg;
    });
    rows.resize(std::min<size_t>(rows.size(), static_cast<size_t>(worst)));
    std::filesystem::create_directories(out / "render");
    for (const mc::CaseMin& m : rows) {
      ScenarioSpec dispersed = mc::disperse(scene, o.seed, static_cast<std::uint64_t>(m.case_index), nullptr);
      dispersed.release.strategy = m.strategy;
      const Model model = buildModel(dispersed);
      const std::string title = scene.title + ", case " + std::to_string(m.case_index);
      VideoJob job;
      job.out = (out / "render" / ("case_" + std::to_string(m.case_index) + "_" + m.strategy + ".mp4")).string();
      job.mesh_path = meshPathFor(model.scene);
      job.mesh_placement = model.scene.vehicle.mesh_placement;
      job.font_path = defaultFontPath();
      const std::vector<RecordedRun> runs = {
          flyForRender(model, mc::caseSeed(o.seed, static_cast<std::uint64_t>(m.case_index)), title)};
      const VideoReport r = renderVideo(runs, job);
      std::cout << "rendered case " << m.case_index << " " << m.strategy << " (min total AoA "
                << formatNumber(std::round(m.min_alpha_total_deg * 10) / 10) << " deg): " << job.out << ", " << r.frames
                << " frames\n";
    }
  }
  return 0;
}

}  // namespace chutesim::cli
