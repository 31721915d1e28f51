// chutesim bench [SCENE] [--repeats N]
#include <cstdio>
#include <iostream>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "scene/scenario_reader.h"
#include "sim/benchmark.h"

namespace chutesim::cli {

int verbBench(const Args& args) {
  const std::vector<OptionDecl> decls = {
      {"repeats", true, "runs to take the best of (default 3)"},
      {"help", false, "this text"},
  };
  const Arguments a(args, decls);
  if (a.has("help")) {
    std::cout << "usage: chutesim bench [SCENE] [--repeats N]\n\n"
                 "Flies SCENE (default scenes/drogue_failure.xml) without recording and prints the cost per\n"
                 "physics step, the real-time factor, and the ratio to a bare Bullet world with the same\n"
                 "bodies. Build Release for meaningful figures.\n\n"
              << optionsHelp(decls);
    return 0;
  }
  if (a.positional().size() > 1) throw UsageError{"takes at most one SCENE"};
  const std::string path = a.positional().empty() ? "scenes/drogue_failure.xml" : a.positional()[0];
  const Model model = buildModel(readScenario(path));
  const BenchReport r = benchmarkScene(model, static_cast<int>(a.unsignedValue("repeats", 3)));
  char line[800];
  std::snprintf(line, sizeof line,
                "chutesim bench: %s\n"
                "  steps                      %lld of %.4f s (%.1f s simulated)\n"
                "  full world                 %.2f us/step, %.2f s wall, real-time factor %.1f\n"
                "  bare Bullet world          %.2f us/step (same bodies as they deploy, up to %d; no forces, no risers)\n"
                "  ratio full / bare          %.2f\n",
                path.c_str(), r.steps, model.scene.integration.step_s, r.sim_time_s, r.us_per_step, r.wall_s,
                r.real_time_factor, r.bare_us_per_step, r.bodies, r.ratio_to_bare);
  std::cout << line;
  const PredictorBench p = benchmarkPredictor(model);
  std::snprintf(line, sizeof line,
                "  predictor, per call         at window start (5 s left): %.1f us median\n"
                "                              across the window (%d calls): %.1f us median, %.1f us worst\n"
                "                              worst = %.2f %% of the %.0f ms frame\n",
                p.start_us, p.calls, p.median_us, p.worst_us, 100 * p.frame_fraction, 1000 * p.period_s);
  std::cout << line;
  return 0;
}

}  // namespace chutesim::cli
