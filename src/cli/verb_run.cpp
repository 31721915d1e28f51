// chutesim run SCENE [--out DIR] [--seed N] [--case N] ...
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/arguments.h"
#include "cli/output_folder.h"
#include "cli/progress_bar.h"
#include "cli/run_overrides.h"
#include "core/number_format.h"
#include "core/quoted_input.h"
#include "sim/oracle.h"
#include "cli/verbs.h"
#include "core/input_error.h"
#include "mc/campaign.h"
#include "mc/dispersion.h"
#include "scene/scenario_reader.h"
#include "sim/csv_timeseries_writer.h"
#include "sim/model.h"
#include "sim/run_outputs.h"
#include "sim/simulation.h"
#include "sim/snapshot_file.h"

namespace chutesim::cli {

const VerbSpec kRunVerb{
    "run", "fly one case of a scene and write its time history, events and summary",
    "SCENE", Operands::kOne,
    optionGroups({
        {{"out", "DIR", "output folder (default out/run): timeseries.csv, events.csv, summary.json, sdr_parameters.txt"},
         {"seed", "N", "seed of the case's random streams (turbulence), default 1; with --case, the campaign's seed"},
         {"case", "N", "fly case N of the campaign SCENE exactly as `chutesim mc` flies it: its dispersions drawn"}},
        runOverrideOptions(),
        {{"snapshots", "", "also write DIR/snapshots.csv, the renderer's input (chutesim render --from DIR)"},
         {"snapshot-every", "S", "with --snapshots: seconds between snapshots (default 4 steps, 0.01 s); a video at F fps "
                                 "moves smoothly up to 1/F s, and the file shrinks in proportion"},
         forceOption(), quietOption()},
    }),
    "Flies one case of SCENE from drogue deployment to 20 s (or the scene's run_after_release)\n"
    "after the drogue release, or with <sequence end=\"splashdown\"> on to the surface (landing\n"
    "time, speeds and point), prints a summary table and writes the run's files.\n",
    {},
    {"chutesim run scenes/nominal.xml --out out/nominal",
     "chutesim run scenes/drogue_failure.xml --strategy predictor --out out/predictor",
     "chutesim run scenes/campaigns/drogue_failure.xml --case 1352 --strategy baseline --out out/case_1352"}};

int verbRun(const Arguments& a) {
  ScenarioSpec scene = readScenario(a.positional()[0]);
  RunOptions options;
  options.seed = a.unsignedValue("seed", 1);
  // One case of a campaign: the dispersed scene and the case's seed, as the campaign derives them
  // (mc/campaign.cpp), so that its time history can be studied, plotted or rendered.
  if (a.has("case")) {
    const auto index = static_cast<unsigned long long>(a.boundedValue("case", 0, 0, 9999999));  // mc's --cases at most
    std::vector<mc::DrawnValue> drawn;
    scene = mc::disperse(scene, options.seed, index, &drawn);
    options.seed = mc::caseSeed(options.seed, index);
    std::cout << "case " << index << " of " << scene.path << ": " << drawn.size() << " dispersed values, case seed "
              << options.seed << "\n";
  }
  applyRunOverrides(a, scene);
  const Model model = buildModel(scene);
  if (const auto every = a.value("snapshot-every")) {
    if (!a.has("snapshots")) throw UsageError{"--snapshot-every needs --snapshots"};
    const double step = model.scene.integration.step_s;
    const double s = *a.decimalValue("snapshot-every", step, 10.0, "seconds (one step and up)");
    options.snapshot_every = static_cast<int>(std::lround(s / step));
  }
  const std::filesystem::path out = a.value("out").value_or("out/run");
  claimOutputFolder(out.string(), "chutesim run", {false, a.has("force")});

  // The oracle tries the window on its grid, then the best release is flown again and recorded.
  if (model.scene.release.strategy == "oracle") {
    ProgressBar bar("oracle", "trials", a.has("quiet"));
    const OracleResult oracle = runOracle(model, options.seed, model.scene.release.oracle_grid_s,
                                          [&bar](int done, int total) { bar.update(done, total); });
    bar.finish();
    writeOracleCsv(oracle, (out / "oracle.csv").string());
    if (oracle.best < 0) throw std::runtime_error("oracle: no trial completed");
    options.release_offset_s = oracle.best_offset_s;
    std::cout << "oracle: " << oracle.trials.size() << " release times tried every "
              << formatNumber(model.scene.release.oracle_grid_s) << " s; best "
              << formatNumber(oracle.best_min_alpha_total_deg) << " deg min total AoA, "
              << formatNumber(oracle.best_offset_s) << " s after window open (oracle.csv)\n";
  }
  std::unique_ptr<SnapshotFileWriter> snapshots;
  if (a.has("snapshots")) {
    snapshots = std::make_unique<SnapshotFileWriter>((out / "snapshots.csv").string());
    options.snapshots = snapshots.get();
  }
  long rows = 0;
  const CaseResult result = flyRecorded(model, options, out.string(), &rows);
  if (snapshots) snapshots->close();
  printSummaryTable(result, model, std::cout);
  std::cout << "  wrote " << (out / "timeseries.csv").string() << " (" << rows << " rows), events.csv, summary.json, sdr_parameters.txt\n";
  if (result.outcome == Outcome::kNumericFault) {
    std::cerr << "chutesim run: " << result.diagnostic << "\n";
    return kExitNumericFault;
  }
  return result.outcome == Outcome::kCompleted ? 0 : 1;
}

}  // namespace chutesim::cli
