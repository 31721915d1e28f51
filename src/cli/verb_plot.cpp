// chutesim plot DIR [--case N]   (DIR a campaign folder, or one run's folder)
// The figures of a campaign folder and its report.md: the campaign-wide figures from cases.csv, and
// the time-history figures of one case, which is flown again here by every strategy of the campaign
// (bit-identical to its campaign rows) with its time history recorded.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>

#include "cli/arguments.h"
#include "cli/child_process.h"
#include "cli/data_folder.h"
#include "cli/progress_bar.h"
#include "cli/verbs.h"
#include "core/output_file.h"
#include "core/json_string.h"
#include "core/number_format.h"
#include "core/quoted_input.h"
#include "mc/campaign.h"
#include "mc/campaign_files.h"
#include "mc/campaign_manifest.h"
#include "mc/dispersion.h"
#include "scene/scenario_reader.h"
#include "sim/model.h"
#include "sim/run_outputs.h"

namespace chutesim::cli {
namespace {

namespace fs = std::filesystem;

std::string plotScript() {
  if (const char* env = std::getenv("CHUTESIM_PLOT_SCRIPT")) return env;
  return dataPath("tools/plot_campaign.py");
}

// The case that shows the algorithms apart best: the largest gain of the predictor over the
// baseline in min total AoA, or without both, the lowest min total AoA of the first strategy.
long chooseCase(const std::string& cases_csv, const std::vector<std::string>& strategies) {
  std::map<long, std::map<std::string, double>> mins;
  for (const mc::CaseMin& m : mc::completedMins(cases_csv)) mins[m.case_index][m.strategy] = m.min_alpha_total_deg;
  const bool paired = std::count(strategies.begin(), strategies.end(), "baseline") &&
                      std::count(strategies.begin(), strategies.end(), "predictor");
  long best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (const auto& [index, by] : mins) {
    double score = 0;
    if (paired) {
      if (!by.count("baseline") || !by.count("predictor")) continue;
      score = by.at("predictor") - by.at("baseline");
    } else {
      if (!by.count(strategies.front())) continue;
      score = -by.at(strategies.front());
    }
    if (score > best_score) {
      best_score = score;
      best = index;
    }
  }
  if (best < 0) throw std::runtime_error(cases_csv + ": no completed case to plot");
  return best;
}



}  // namespace

const VerbSpec kPlotVerb{
    "plot", "draw the figures of a campaign or of one run and write its report.md",
    "DIR", Operands::kOne,
    {{"case", "N", "the case whose time histories are drawn (default: the largest predictor gain over baseline)"},
     quietOption()},
    "Draws the figures of the campaign folder DIR into DIR/plots and writes DIR/report.md with\n"
    "them and the summary table: min total AoA histograms and densities per strategy (paper\n"
    "figures 16 and 18), alpha against beta at bag extraction (figure 17), min total AoA against\n"
    "every dispersed input, for splashdown scenes the landing points with each strategy's mean\n"
    "and 3-sigma ellipse, and for one case flown again with its time history: the predictor's\n"
    "energy and time to go (figure 15), the RSS and pitch-rate percentages (figures 10 and 12),\n"
    "and the phase planes with the release point (figures 9 and 11). Needs python3 with\n"
    "matplotlib, numpy and scipy (Debian: python3-matplotlib python3-scipy).\n"
    "\n"
    "With a run folder (chutesim run --out DIR) it draws that run into DIR/plots and DIR/report.md:\n"
    "altitude, speed, Mach and q; alpha, beta and total AoA with the trim and the 90 deg line; p, q\n"
    "and r; riser tensions and drag areas; the phase planes with the release; and the strategy's\n"
    "percentages, energy or predicted outcomes with its time to go. Events are marked on every time\n"
    "axis.\n",
    {},
    {"chutesim plot out/df",
     "chutesim plot out/df --case 1352",
     "chutesim plot out/nominal"}};

// A run folder (chutesim run): its figures and report by tools/plot_run.py.
int plotRun(const Arguments& a, const fs::path& dir) {
  if (a.has("case")) throw UsageError{"--case picks a case of a campaign; " + dir.string() + " is one run"};
  std::cout.flush();  // before the child writes to the same stream
  const std::string script = std::getenv("CHUTESIM_PLOT_RUN_SCRIPT") ? std::getenv("CHUTESIM_PLOT_RUN_SCRIPT")
                                                                      : dataPath("tools/plot_run.py");
  const int rc = runProgram({plotPython(), script, dir.string()});
  if (rc != 0) throw std::runtime_error("the plot script failed (exit " + std::to_string(rc) + ")");
  return 0;
}

int verbPlot(const Arguments& a) {
  const fs::path dir = a.positional()[0];
  std::error_code ec;
  if (!fs::exists(dir / "campaign.json", ec)) {
    if (fs::exists(dir / "timeseries.csv", ec) && fs::exists(dir / "summary.json", ec)) return plotRun(a, dir);
    throw UsageError{quotedInput(dir.string(), kQuotedPathChars) +
                     " is neither a campaign folder (campaign.json) nor a run folder (timeseries.csv, summary.json)"};
  }
  const std::string script = plotScript();  // found (or refused) before any case is flown
  const mc::CampaignManifest manifest = mc::readManifest((dir / "campaign.json").string());
  const std::string cases_csv = (dir / "cases.csv").string();
  const long index = a.has("case") ? static_cast<long>(a.boundedValue("case", 0, 0, std::max(manifest.cases - 1, 0L)))
                                    : chooseCase(cases_csv, manifest.strategies);

  // The chosen case, flown as the campaign flew it, by every strategy but the oracle.
  const ScenarioSpec nominal = readScenario(manifest.scene);
  const std::string differs = mc::manifestDifference(
      manifest, mc::campaignManifest(nominal, manifest.seed, manifest.cases, manifest.strategies, manifest.shard_index,
                                     manifest.shard_count, manifest.oracle_grid_s), true);
  if (!differs.empty()) {
    throw std::runtime_error(manifest.scene + " no longer flies the campaign of " + dir.string() + " (" + differs + ")");
  }
  const ScenarioSpec dispersed = mc::disperse(nominal, manifest.seed, static_cast<std::uint64_t>(index), nullptr);
  const Model model = buildModel(dispersed);
  const fs::path case_dir = dir / ("case_" + std::to_string(index));
  const long flights = static_cast<long>(std::count_if(manifest.strategies.begin(), manifest.strategies.end(),
                                                       [](const std::string& s) { return s != "oracle"; }));
  ProgressBar bar("plot: case " + std::to_string(index), "flights", a.has("quiet"));
  long flown_count = 0;
  for (const std::string& strategy : manifest.strategies) {
    if (strategy == "oracle") continue;
    Model flown = model;
    flown.scene.release.strategy = strategy;
    RunOptions options;
    options.seed = mc::caseSeed(manifest.seed, static_cast<std::uint64_t>(index));
    flyRecorded(flown, options, (case_dir / strategy).string());
    bar.update(++flown_count, flights);
  }
  bar.finish();
  // The strategies' thresholds, for the percentage figures.
  writeAtomically((case_dir / "release_parameters.json").string(),
                  "{\"trigger_pct\": " + jsonNumber(model.scene.release.trigger_pct) + ", \"pitch_band_pct\": " +
                      jsonNumber(model.scene.release.pitch_band_pct) + ", \"rate_hz\": " +
                      jsonNumber(model.scene.release.rate_hz) + "}\n");
  std::cout << "chutesim plot: case " << index << " flown by every strategy into " << case_dir.string() << "\n";
  std::cout.flush();  // before the child writes to the same stream
  const int rc = runProgram({plotPython(), script, dir.string(), "--case", std::to_string(index)});
  if (rc != 0) throw std::runtime_error("the plot script failed (exit " + std::to_string(rc) + ")");
  return 0;
}

}  // namespace chutesim::cli
