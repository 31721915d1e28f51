// chutesim bench [SCENE] [--repeats N] | chutesim bench --all [SCENE] [--cases N] | chutesim bench --campaign SCENE
// | chutesim bench --stress SCENE [--repeats N] | chutesim bench --render [SCENE]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/verbs.h"
#include "cli/progress_bar.h"
#include "cli/render_job.h"
#include "mc/campaign.h"
#include "scene/scenario_reader.h"
#include "sim/benchmark.h"

namespace chutesim::cli {
namespace {

std::vector<int> threadList(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : commaList(text)) {
    int t = 0;
    try {
      t = std::stoi(item);
    } catch (const std::exception&) {
      t = 0;
    }
    if (t < 1 || t > 256) throw UsageError{"--threads wants a list of counts 1 to 256, e.g. 1,2; got '" + text + "'"};
    out.push_back(t);
  }
  return out;
}

// One campaign timed at one thread count.
struct CampaignRun {
  int threads = 0;
  double wall_s = 0;
  mc::CampaignReport report;
};

// The campaign benchmark (issue 4): the same campaign at each thread count, in a scratch folder.
std::vector<CampaignRun> measureCampaign(const ScenarioSpec& scene, long cases, const std::vector<int>& threads) {
  namespace fs = std::filesystem;
  mc::CampaignOptions o;
  o.cases = cases;
  std::vector<CampaignRun> out;
  for (const int t : threads) {
    o.threads = t;
    o.out_dir = (fs::temp_directory_path() / ("chutesim-bench-" + std::to_string(getpid()) + "-" + std::to_string(t))).string();
    fs::remove_all(o.out_dir);
    ProgressBar bar("bench " + std::to_string(t) + " thread" + (t > 1 ? "s" : ""), "rows");
    const auto start = std::chrono::steady_clock::now();
    CampaignRun run;
    run.threads = t;
    run.report = mc::runCampaign(scene, o, [&bar](long done, long total) { bar.update(done, total); });
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bar.finish();
    fs::remove_all(o.out_dir);
    out.push_back(run);
  }
  return out;
}

// Cases per second, the physics steps flown and their cost per thread against a bare Bullet world,
// the shared ride's saving, and the speed-up over the first thread count.
int benchCampaign(const Arguments& a) {
  const std::string path = *a.value("campaign");
  const ScenarioSpec scene = readScenario(path);
  const long cases = static_cast<long>(a.boundedValue("cases", 100, 1, 1000000));
  const std::vector<int> threads = threadList(a.value("threads").value_or("1,2"));
  const BenchReport bare = benchmarkScene(buildModel(scene), 1);
  std::printf("chutesim bench --campaign %s: %ld cases x %zu strategies (%s)\n", path.c_str(), cases,
              mc::CampaignOptions{}.strategies.size(), "time, baseline, modified, predictor");
  std::printf("  bare Bullet world: %.2f us/step (the nominal case's bodies, no forces, no risers)\n", bare.bare_us_per_step);
  const std::vector<CampaignRun> runs = measureCampaign(scene, cases, threads);
  for (const CampaignRun& run : runs) {
    const mc::CampaignReport& r = run.report;
    const int t = run.threads;
    const double wall = run.wall_s;
    const double us_per_step = 1e6 * wall * t / static_cast<double>(r.steps_flown);
    std::printf("  %d thread%s: %.1f s wall, %.2f cases/s, %.2f rows/s; %.3g steps flown (straight runs: %.3g, "
                "shared ride x%.2f); %.2f us/step per thread = %.2f x bare; 3000 cases: %.1f min\n",
                t, t > 1 ? "s" : " ", wall, static_cast<double>(cases) / wall,
                static_cast<double>(r.rows_written) / wall, static_cast<double>(r.steps_flown),
                static_cast<double>(r.steps_straight),
                static_cast<double>(r.steps_straight) / static_cast<double>(r.steps_flown), us_per_step,
                us_per_step / bare.bare_us_per_step, 3000.0 / (static_cast<double>(cases) / wall) / 60.0);
    if (t != runs.front().threads) {
      std::printf("  speed-up %d -> %d threads: %.2f\n", runs.front().threads, t, runs.front().wall_s / wall);
    }
    if (r.failures > 0) std::printf("  (%ld rows failed)\n", r.failures);
  }
  return 0;
}

// The riser-contact benchmark (issue 7): the stress scene with its riser lines against the same
// scene with every riser two-point, per physics step, best of `repeats`.
// With where the lines' time goes: their rows solved per physics step, what each costs, and what
// the block elimination alone costs per row on a system of the same mean size (the floor of an
// implicit line with that many nodes: every row is eliminated once per solve).
struct StressBench {
  BenchReport lines, two_point;
  double solves_per_line_step = 0;
  double rows_per_step = 0;       // rows solved per physics step, all lines
  double ns_per_row = 0;          // the lines' extra cost over the two-point scene, per row solved
  double elimination_ns_per_row = 0;
  double floor_ratio = 0;         // two-point plus the elimination alone of those rows, / two-point
};
StressBench measureStress(const std::string& path, int repeats) {
  const ScenarioSpec scene = readScenario(path);
  ScenarioSpec two_point = scene;
  for (ParachuteSpec& p : two_point.parachutes) p.riser.line.reset();
  const Model lines = buildModel(scene);
  if (!lines.hasRiserLines()) throw UsageError{"--stress " + path + ": no riser is a <line>"};
  StressBench b{benchmarkScene(lines, repeats), benchmarkScene(buildModel(two_point), repeats)};
  const LineWork& w = b.lines.lines;
  if (w.steps <= 0 || w.solves <= 0 || b.lines.steps <= 0) return b;
  b.solves_per_line_step = static_cast<double>(w.solves) / static_cast<double>(w.steps);
  b.rows_per_step = static_cast<double>(w.rows_solved) / static_cast<double>(b.lines.steps);
  b.ns_per_row = 1e3 * (b.lines.us_per_step - b.two_point.us_per_step) / b.rows_per_step;
  const long mean_rows = std::max(2L, std::lround(static_cast<double>(w.rows_solved) / static_cast<double>(w.solves)));
  b.elimination_ns_per_row = benchmarkBlockSolve_ns_per_row(static_cast<int>(mean_rows));
  b.floor_ratio = (b.two_point.us_per_step + 1e-3 * b.rows_per_step * b.elimination_ns_per_row) / b.two_point.us_per_step;
  return b;
}

void printLineWork(const StressBench& b) {
  std::printf("  riser lines: %.2f solves per line step, %.0f rows solved per physics step, %.0f ns per row\n"
              "  (the lines' extra time); the block elimination alone %.0f ns per row, so at this node count\n"
              "  the elimination alone sets a floor of %.2f x two-point\n",
              b.solves_per_line_step, b.rows_per_step, b.ns_per_row, b.elimination_ns_per_row, b.floor_ratio);
}

int benchStress(const std::string& path, int repeats) {
  const StressBench b = measureStress(path, repeats);
  const BenchReport& with = b.lines;
  const BenchReport& without = b.two_point;
  char line[900];
  std::snprintf(line, sizeof line,
                "chutesim bench --stress %s (best of %d)\n"
                "  riser lines          %8.2f us/step  %lld steps  %.2f s wall  real-time factor %.1f\n"
                "  two-point risers     %8.2f us/step  %lld steps  %.2f s wall  real-time factor %.1f\n"
                "  ratio lines / two-point  %.2f\n",
                path.c_str(), repeats, with.us_per_step, with.steps, with.wall_s, with.real_time_factor,
                without.us_per_step, without.steps, without.wall_s, without.real_time_factor,
                with.us_per_step / without.us_per_step);
  std::cout << line;
  printLineWork(b);
  return 0;
}

// The rendering benchmark (issue 5): 10 s of a case around its release at 1280x720 and 30 fps,
// drawn and encoded to a scratch MP4; drawing and encoding are timed apart. ffmpeg encodes in its own
// process, so the encoding time here is what the renderer waits for the pipe.
struct RenderBench {
  VideoReport video;
  double wall_s = 0;
  double realTime() const { return static_cast<double>(video.frames) / wall_s / 30.0; }
};
RenderBench measureRender(const std::string& path, int width, int height, const Antialiasing& aa) {
  namespace fs = std::filesystem;
  const Model model = buildModel(readScenario(path));
  const RecordedRun run = flyForRender(model, 1, model.scene.title);
  VideoJob job;
  job.width = width;
  job.height = height;
  job.fps = 30;
  job.antialiasing = aa;
  job.mesh_path = meshPathFor(model.scene);
  job.mesh_placement = model.scene.vehicle.mesh_placement;
  job.font_path = defaultFontPath();
  job.start_s = std::max(0.0, run.label.release_time_s - 3.0);
  job.end_s = job.start_s + 10.0 - 1.0 / job.fps;
  job.out = (fs::temp_directory_path() / ("chutesim-bench-" + std::to_string(getpid()) + ".mp4")).string();
  const auto start = std::chrono::steady_clock::now();
  RenderBench b;
  b.video = renderVideo({run}, job);
  b.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove(job.out);
  return b;
}

int benchRender(const std::string& path, int width, int height, const Antialiasing& aa) {
  const RenderBench b = measureRender(path, width, height, aa);
  const VideoReport& r = b.video;
  const double frames = static_cast<double>(r.frames);
  std::printf("chutesim bench --render: %s, %ld frames of %dx%d, antialiasing: %s (%.1f s of video at 30 fps)\n",
              path.c_str(), r.frames, width, height, antialiasingName(aa).c_str(), frames / 30);
  std::printf("  drawing (render, read back)  %.1f frames/s, %.1f ms/frame\n", frames / r.render_s, 1e3 * r.render_s / frames);
  std::printf("  encoding (waiting on ffmpeg) %.1f frames/s, %.1f ms/frame\n", frames / std::max(r.encode_s, 1e-9),
              1e3 * r.encode_s / frames);
  std::printf("  together                     %.1f frames/s: %.2f x real time\n", frames / b.wall_s, b.realTime());
  return 0;
}

// Issue 19's table: every figure against its baseline measured in this run, and its goal. The
// campaign is timed on `cases` cases at 1 and 2 threads and the 3000 x 4 figure projected from the
// 2-thread rate (a campaign's rate is flat in its size: the cases are independent).
int benchAll(const std::string& scene_path, const std::string& campaign_path, const std::string& stress_path, long cases) {
  const Model model = buildModel(readScenario(scene_path));
  const BenchReport step = benchmarkScene(model, 3);
  const StrategyCallBench predictor = benchmarkStrategyCalls(model, "predictor");
  const StressBench stress = measureStress(stress_path, 2);
  const RenderBench render = measureRender(scene_path, 1280, 720, Antialiasing{});
  const RenderBench multisampled = measureRender(scene_path, 1280, 720, Antialiasing{render::Antialias::kMultisample, 4});
  const std::vector<CampaignRun> campaign = measureCampaign(readScenario(campaign_path), cases, {1, 2});
  const double speedup = campaign[0].wall_s / campaign[1].wall_s;
  const double minutes_3000 = 3000.0 * campaign[1].wall_s / static_cast<double>(cases) / 60.0;
  const double lines_ratio = stress.lines.us_per_step / stress.two_point.us_per_step;
  std::printf("chutesim bench --all: %s, %s, %s (%ld cases)\n", scene_path.c_str(), campaign_path.c_str(),
              stress_path.c_str(), cases);
  std::printf("  %-56s %-38s %6s %8s  %s\n", "figure", "measured / its baseline", "ratio", "goal", "");
  const auto row = [](const char* figure, const std::string& measured, double ratio, const char* goal, bool met) {
    std::printf("  %-56s %-38s %6.2f %8s  %s\n", figure, measured.c_str(), ratio, goal, met ? "met" : "not yet");
  };
  char m[120];
  std::snprintf(m, sizeof m, "%.2f / %.2f us bare Bullet", step.us_per_step, step.bare_us_per_step);
  row("full world per step / bare Bullet, same bodies", m, step.ratio_to_bare, "<= 2", step.ratio_to_bare <= 2.0);
  std::snprintf(m, sizeof m, "%.1f us / 20 us goal (%d RK4 steps)", predictor.worst_us, predictor.worst_steps);
  row("predictor, worst call across the window", m, predictor.worst_us / 20.0, "<= 1", predictor.worst_us <= 20.0);
  std::snprintf(m, sizeof m, "%.1f / %.2f us two-point", stress.lines.us_per_step, stress.two_point.us_per_step);
  row("riser lines per step / two-point risers", m, lines_ratio, "<= 3", lines_ratio <= 3.0);
  std::snprintf(m, sizeof m, "%.1f frames/s / 30 (4x MSAA: %.2f)", static_cast<double>(render.video.frames) / render.wall_s,
                multisampled.realTime());
  row("render + encode 1280x720 30 fps, edge AA / real time", m, render.realTime(), ">= 1.5", render.realTime() >= 1.5);
  std::snprintf(m, sizeof m, "%.1f s / %.1f s", campaign[1].wall_s, campaign[0].wall_s);
  row("campaign, 1 -> 2 threads (speed-up)", m, speedup, ">= 1.9", speedup >= 1.9);
  std::snprintf(m, sizeof m, "%.2f min / 3 min goal", minutes_3000);
  row("3000 x 4 drogue-failure campaign, 2 threads (projected)", m, minutes_3000 / 3.0, "<= 1", minutes_3000 <= 3.0);
  printLineWork(stress);
  return 0;
}

}  // namespace

const VerbSpec kBenchVerb{
    "bench", "measure the cost per physics step and the real-time factor",
    "SCENE", Operands::kOptionalOne,
    {
        {"repeats", "N", "runs to take the best of (default 3)"},
        {"campaign", "SCENE", "benchmark a Monte Carlo campaign of this scene instead"},
        {"cases", "N", "with --campaign: cases (default 100)"},
        {"threads", "LIST", "with --campaign: comma-separated thread counts to compare (default 1,2)"},
        {"stress", "SCENE", "benchmark a riser-contact scene: riser lines against two-point risers, and their cost per row solved"},
        {"render", "", "benchmark rendering and encoding instead: 10 s of SCENE at 30 fps"},
        {"width", "W", "with --render: frame width (default 1280)"},
        {"height", "H", "with --render: frame height (default 720)"},
        antialiasOption(), msaaOption(),
        {"all", "", "every figure of the performance goals, each against its baseline measured in the same run"},
    },
    "Flies SCENE (default scenes/drogue_failure.xml) without recording and prints the cost per\n"
    "physics step, the real-time factor, and the ratio to a bare Bullet world with the same\n"
    "bodies. Build Release for meaningful figures.\n"
    "\n"
    "With --campaign SCENE, flies a campaign of SCENE's dispersed cases by the four strategies at\n"
    "each thread count and prints cases per second, the cost per physics step against a bare\n"
    "Bullet world, the shared ride's saving and the speed-up between thread counts.\n"
    "\n"
    "With --all, measures every figure of the performance goals (docs/benchmarks.md) in one run,\n"
    "each as a ratio against its baseline measured in the same run: the step against a bare Bullet\n"
    "world, the predictor's worst call, riser lines against two-point risers, a video against real\n"
    "time, a campaign at 2 threads against 1, and 3000 x 4 cases projected from --cases (default 100).\n",
    {"chutesim bench --all [SCENE] [--cases N]",
     "chutesim bench --campaign SCENE [--cases N] [--threads LIST]",
     "chutesim bench --stress SCENE [--repeats N]",
     "chutesim bench --render [SCENE] [--width W --height H] [--antialias edge|msaa|none] [--msaa N]"},
    {"chutesim bench",
     "chutesim bench --all",
     "chutesim bench --campaign scenes/campaigns/drogue_failure.xml --cases 100 --threads 1,2",
     "chutesim bench --render"}};

int verbBench(const Arguments& a) {
  if (a.has("all")) {
    return benchAll(a.positional().empty() ? "scenes/drogue_failure.xml" : a.positional()[0],
                    "scenes/campaigns/drogue_failure.xml", "scenes/stress/apex_forward_bag_extraction.xml",
                    static_cast<long>(a.boundedValue("cases", 100, 10, 1000000)));
  }
  if (a.has("campaign")) return benchCampaign(a);
  const int repeats = static_cast<int>(a.boundedValue("repeats", 3, 1, 1000));
  if (a.has("stress")) return benchStress(*a.value("stress"), repeats);
  if (a.has("render")) {
    return benchRender(a.positional().empty() ? "scenes/drogue_failure.xml" : a.positional()[0],
                       static_cast<int>(a.boundedValue("width", 1280, 16, 8192)),
                       static_cast<int>(a.boundedValue("height", 720, 16, 8192)), readAntialiasing(a));
  }
  if (a.positional().size() > 1) throw UsageError{"takes at most one SCENE"};
  const std::string path = a.positional().empty() ? "scenes/drogue_failure.xml" : a.positional()[0];
  const Model model = buildModel(readScenario(path));
  const BenchReport r = benchmarkScene(model, repeats, true);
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
  // Where the step goes: the stages of Simulation::step, each clock reading's cost taken off.
  std::printf("  per stage (one more flight timed stage by stage; %.0f ns per clock reading taken off):\n",
              1e9 * r.lap_cost_s);
  double accounted = 0;
  for (int i = 0; i < StepProfile::kStages; ++i) {
    const double us = 1e6 * r.profile.perStep(static_cast<StepStage>(i), r.lap_cost_s);
    accounted += us;
    std::printf("    %-38s %6.3f us/step  %5.1f %%\n", stepStageName(static_cast<StepStage>(i)), us,
                100.0 * us / r.us_per_step);
  }
  std::printf("    %-38s %6.3f us/step (the untimed flights: %.3f)\n", "sum", accounted, r.us_per_step);
  for (const char* strategy : {"predictor", "robust"}) {
    const StrategyCallBench p = benchmarkStrategyCalls(model, strategy);
    std::snprintf(line, sizeof line,
                  "  %-10s per call         at window start (whole window left): %.1f us median\n"
                  "                              across the window (%d calls): %.1f us median, %.1f us worst\n"
                  "                              worst = %.2f %% of the %.0f ms frame\n"
                  "                              RK4 steps: %d in the worst call, %d at most; %.0f ns per step (median)\n",
                  (std::string(strategy) + ",").c_str(), p.start_us, p.calls, p.median_us, p.worst_us,
                  100 * p.frame_fraction, 1000 * p.period_s, p.worst_steps, p.max_steps, p.ns_per_step);
    std::cout << line;
    if (std::string(strategy) == "predictor") {
      std::printf("                              t_go against an RK4 step per energy (the paper's march): equal in %d of %d\n"
                  "                              calls, at most %d energy steps apart; release now differs in %d\n",
                  p.tgo_equal, p.calls, p.tgo_max_diff_steps, p.release_differs);
    }
  }
  return 0;
}

}  // namespace chutesim::cli
