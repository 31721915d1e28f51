// chutesim run SCENE [--out DIR] [--seed N]
#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "core/input_error.h"
#include "scene/scenario_reader.h"
#include "sim/csv_timeseries_writer.h"
#include "sim/model.h"
#include "sim/run_outputs.h"
#include "sim/simulation.h"

namespace chutesim::cli {

int verbRun(const Args& args) {
  const std::vector<OptionDecl> decls = {
      {"out", true, "output folder (default out/run): timeseries.csv, events.csv, summary.json"},
      {"seed", true, "seed of the case's random streams (turbulence), default 1"},
      {"help", false, "this text"},
  };
  const Arguments a(args, decls);
  if (a.has("help")) {
    std::cout << "usage: chutesim run SCENE [--out DIR] [--seed N]\n\n"
                 "Flies one case of SCENE from drogue deployment to 20 s (or the scene's run_after_release)\n"
                 "after the drogue release, prints a summary table and writes the run's files.\n\n"
              << optionsHelp(decls);
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError{"needs exactly one SCENE"};
  const ScenarioSpec scene = readScenario(a.positional()[0]);
  const Model model = buildModel(scene);
  const std::filesystem::path out = a.value("out").value_or("out/run");
  std::filesystem::create_directories(out);

  CsvTimeseriesWriter series((out / "timeseries.csv").string());
  RunOptions options;
  options.seed = a.unsignedValue("seed", 1);
  options.sink = &series;
  Simulation sim(model, options);
  const CaseResult result = sim.run();
  writeEventsCsv(result, (out / "events.csv").string());
  writeSummaryJson(result, model, (out / "summary.json").string());
  printSummaryTable(result, model, std::cout);
  std::cout << "  wrote " << (out / "timeseries.csv").string() << " (" << series.rows() << " rows), events.csv, summary.json\n";
  if (result.outcome == Outcome::kNumericFault) {
    std::cerr << "chutesim run: " << result.diagnostic << "\n";
    return kExitNumericFault;
  }
  return result.outcome == Outcome::kCompleted ? 0 : 1;
}

}  // namespace chutesim::cli
