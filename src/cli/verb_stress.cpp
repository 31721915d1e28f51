// chutesim stress SCENE --grid NAME=lo:hi:step [--grid ...] [--event E] [--cases N] [--seed S]
//                       [--threads T] [--out DIR] [--resume] [--no-plots]
// A riser-contact sweep (issue 7): the capsule's air angles and rates imposed at an event over a
// grid, each point flown for N dispersed cases with riser lines touching the capsule; the folder
// holds stress.json, runs.csv, contacts.csv, grid.csv and, drawn by tools/plot_stress.py, the
// contact map on the unwrapped capsule and the damage heat map over the grid.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "cli/arguments.h"
#include "cli/data_folder.h"
#include "cli/output_folder.h"
#include "cli/child_process.h"
#include "cli/progress_bar.h"
#include "cli/verbs.h"
#include "core/folder_lock.h"
#include "core/number_format.h"
#include "mc/stress_sweep.h"
#include "scene/scenario_reader.h"

namespace chutesim::cli {
namespace {

std::string stressPlotScript() {
  if (const char* env = std::getenv("CHUTESIM_STRESS_PLOT_SCRIPT")) return env;
  return dataPath("tools/plot_stress.py");
}



}  // namespace

const VerbSpec kStressVerb{
    "stress", "sweep attitudes and rates at an event with riser lines: where and how hard risers touch",
    "SCENE", Operands::kOne,
    {
        {"grid", "NAME=lo:hi:step", "or NAME=v1,v2,...; NAME: alpha_deg beta_deg p_dps q_dps r_dps (repeat for more axes)", true},
        {"event", "E", "when the grid's state is imposed: start, drogue_mortar, drogue_line_stretch, release, bag_extraction, main_line_stretch (default: the scene's <impose>, else release)"},
        {"cases", "N", "dispersed cases per grid point (default 1; case k is the same draw at every point)"},
        {"seed", "S", "sweep seed (default 1)"},
        threadsOption(),
        {"out", "DIR", "sweep folder (default out/stress)"},
        {"resume", "", "keep the finished runs of an interrupted sweep in --out and fly the rest"},
        forceOption(), quietOption(),
        {"no-plots", "", "write the CSV files only (no Python)"},
    },
    "Sweeps the capsule's attitude and rates, imposed at EVENT, over a grid, with the scene's riser\n"
    "lines (<riser><line/></riser>) touching the capsule. Each grid point flies N cases dispersed as\n"
    "in a campaign. DIR gets stress.json, runs.csv (one row per point and case), contacts.csv (one\n"
    "row per contact interval: riser, node, zone, place on the capsule, peak normal force, slide,\n"
    "damage), grid.csv (per point) and plots/contact_map.png, plots/damage_grid.png.\n",
    {},
    {"chutesim stress scenes/stress/apex_forward_bag_extraction.xml --grid alpha_deg=30:165:15 --grid q_dps=-40:50:10 --out out/sweep"}};

int verbStress(const Arguments& a) {
  mc::StressOptions o;
  try {
    for (const std::string& g : a.values("grid")) o.grid.push_back(mc::parseGridAxis(g));
  } catch (const std::invalid_argument& e) {
    throw UsageError{e.what()};
  }
  if (o.grid.empty()) throw UsageError{"needs at least one --grid NAME=lo:hi:step"};
  o.cases_per_point = static_cast<long>(a.boundedValue("cases", 1, 1, 100000));
  o.seed = a.unsignedValue("seed", 1);
  o.threads = static_cast<int>(a.boundedValue("threads", std::clamp(std::thread::hardware_concurrency(), 1u, 256u), 1, 256));
  o.out_dir = a.value("out").value_or("out/stress");
  o.resume = a.has("resume");
  const ScenarioSpec scene = readScenario(a.positional()[0]);
  o.event = a.value("event").value_or(scene.impose ? scene.impose->event : "release");
  if (o.resume && a.has("force")) throw UsageError{"--resume continues a folder, --force clears it: not both"};
  makeOutputFolder(o.out_dir);  // a folder no file can go to is refused before the lock and the work
  const FolderLock lock(o.out_dir, "chutesim stress");  // through the plots, which write there too
  claimOutputFolder(o.out_dir, "chutesim stress", {o.resume, a.has("force")});

  ProgressBar bar("stress", "runs", a.has("quiet"));
  const auto start = std::chrono::steady_clock::now();
  mc::StressReport report;
  try {
    report = mc::runStress(scene, o, [&bar](long done, long total) { bar.update(done, total); });
  } catch (const std::invalid_argument& e) {
    throw UsageError{e.what()};
  }
  bar.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "chutesim stress: " << a.positional()[0] << "  " << counted(report.points, "grid point") << " x "
            << counted(o.cases_per_point, "case") << " at " << o.event << "; " << counted(report.runs_written, "run")
            << " flown, " << report.runs_resumed
            << " resumed, " << report.failures << " failed\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %.1f s wall on %d thread%s, %.2f runs/s, %.2f us per physics step per thread\n", wall,
                o.threads, o.threads == 1 ? "" : "s", static_cast<double>(report.runs_written) / std::max(wall, 1e-9),
                report.steps > 0 ? 1e6 * wall * o.threads / static_cast<double>(report.steps) : 0.0);
  std::cout << line;
  const std::filesystem::path out(o.out_dir);
  std::cout << "wrote " << (out / "runs.csv").string() << ", contacts.csv, grid.csv, stress.json\n";
  if (a.has("no-plots")) return 0;
  const int rc = runProgram({plotPython(), stressPlotScript(), out.string()});
  if (rc != 0) {
    std::cerr << "chutesim stress: the plot script failed (exit " << rc << "); the CSV files are complete\n";
    return 1;
  }
  return 0;
}

}  // namespace chutesim::cli
