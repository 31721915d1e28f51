// chutesim render SCENE [--case N] [--strategy S] --out FILE.mp4 [--width W --height H --fps F]
//                 [--frames DIR] [--camera chase|side|wide] [--start S] [--end S]
// chutesim render --compare SCENE --case N --strategies A,B --out FILE.mp4 ...
// chutesim render --from RUN_DIR --out FILE.mp4 ...
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/output_folder.h"
#include "cli/progress_bar.h"
#include "cli/render_job.h"
#include "cli/run_overrides.h"
#include "cli/verbs.h"
#include "core/number_format.h"
#include "core/quoted_input.h"
#include "mc/campaign.h"
#include "mc/dispersion.h"
#include "core/log.h"
#include "render/camera.h"
#include "render/video_format.h"
#include "scene/scenario_reader.h"

namespace chutesim::cli {
namespace {


int dimension(const Arguments& a, const std::string& name, int fallback, int lo, int hi) {
  return static_cast<int>(a.boundedValue(name, fallback, lo, hi));
}

double seconds(const Arguments& a, const std::string& name) {
  return a.decimalValue(name, 0, 1e9, "a time in seconds").value_or(-1);
}

// The video's path, checked before anything is flown: a container its extension names, in a
// folder that exists and can be written.
void checkVideoPath(const std::string& out) {
  if (render::videoFormatFor(out) == nullptr) {
    throw UsageError{"--out: a video is " + render::videoExtensions() + " (the extension picks the container), got " +
                     quotedInput(out, kQuotedPathChars)};
  }
  const std::filesystem::path folder = std::filesystem::path(out).parent_path();
  const std::string shown = quotedInput(folder.string(), kQuotedPathChars);
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) throw UsageError{"--out: no folder " + shown};
  if (::access(folder.empty() ? "." : folder.c_str(), W_OK) != 0) {
    throw UsageError{"--out: the folder " + (folder.empty() ? std::string("'.'") : shown) + " cannot be written"};
  }
}

std::vector<std::string> twoStrategies(const std::string& text) {
  const std::vector<std::string> two = commaList(text);
  if (two.size() != 2) throw UsageError{"--strategies wants two strategies A,B, got '" + text + "'"};
  for (const std::string& s : two) requireStrategyName(s, "--strategies");
  return two;
}



}  // namespace

const VerbSpec kRenderVerb{
    "render", "render a case (or two strategies side by side) to a video, offscreen",
    "SCENE", Operands::kOptionalOne,
    optionGroups({
        {{"out", "FILE.mp4", "the video (required unless --frames): .mp4, .mkv or .mov hold H.264, .webm VP9"},
         {"case", "N", "fly case N of the campaign SCENE (its dispersions drawn as `chutesim mc` draws them)"},
         {"seed", "S", "seed of the case (default 1); with --case, the campaign's seed"}},
        runOverrideOptions(),
        {{"compare", "", "render the same case released by two strategies side by side (with --strategies A,B)"},
         {"strategies", "A,B", "with --compare: the two strategies, e.g. baseline,predictor"},
         {"from", "RUN_DIR", "render a recorded run folder (chutesim run --snapshots) instead of flying SCENE"},
         {"frames", "DIR", "also write every frame as a PNG into this folder"},
         {"width", "W", "frame width in pixels, even (default 1280)"},
         {"height", "H", "frame height in pixels, even (default 720)"},
         {"fps", "F", "frames per second (default 30)"},
         antialiasOption(), msaaOption(),
         {"distance", "M", "the camera's distance in m (default by camera, in capsule radii: chase 8.1, side 22, canopies 7)"},
         {"camera", "chase|side|wide|canopies", "chase follows the capsule, side is a fixed side view, wide shows the whole cluster (with a close-up of the capsule when it is small), canopies looks up past the capsule at its canopies (default chase)"},
         {"start", "S", "first frame's time in s (default: 4 s before the window opens)"},
         {"end", "S", "last frame's time in s (default: 12 s after the release)"},
         forceOption(), quietOption()},
    }),
    "Renders a case offscreen (OSMesa, no GPU) and encodes it with ffmpeg: the capsule, canopies\n"
    "scaled by their inflation, risers coloured by tension and slack when slack, sky and sea, and a\n"
    "HUD with time, phase, altitude, speed, total AoA (number and dial), body rates, the strategy,\n"
    "the window and release, and APEX FORWARD when total AoA is below 90 deg. --compare flies the\n"
    "same dispersed case with two strategies and shows them side by side on a common clock.\n",
    {"chutesim render --compare SCENE --case N --strategies A,B --out FILE.mp4 ...",
     "chutesim render --from RUN_DIR --out FILE.mp4 ..."},
    {"chutesim render scenes/drogue_failure.xml --strategy predictor --out out/predictor.mp4",
     "chutesim render --compare scenes/campaigns/drogue_failure.xml --case 1352 --strategies baseline,predictor --out out/compare.mp4 --camera wide",
     "chutesim render --from out/nominal --out out/nominal.webm --width 640 --height 360"}};

int verbRender(const Arguments& a) {
  VideoJob job;
  job.out = a.value("out").value_or("");
  job.frames_dir = a.value("frames").value_or("");
  if (job.out.empty() && job.frames_dir.empty()) throw UsageError{"needs --out FILE.mp4 (or --frames DIR)"};
  if (!job.out.empty()) checkVideoPath(job.out);
  if (!job.frames_dir.empty()) claimOutputFolder(job.frames_dir, "chutesim render", {false, a.has("force")});
  job.width = dimension(a, "width", 1280, 16, 7680);
  job.height = dimension(a, "height", 720, 16, 4320);
  if (job.width % 2 || job.height % 2) throw UsageError{"--width and --height must be even (H.264 4:2:0)"};
  job.fps = dimension(a, "fps", 30, 1, 240);
  job.antialiasing = readAntialiasing(a);
  job.camera = a.value("camera").value_or("chase");
  if (!render::cameraModeNamed(job.camera)) {
    throw UsageError{"--camera must be chase, side, wide or canopies, got " + quotedInput(job.camera)};
  }
  job.distance_m = a.decimalValue("distance", 1, 100000, "metres").value_or(0);
  job.start_s = seconds(a, "start");
  job.end_s = seconds(a, "end");
  // --end equal to --start is one frame, a still.
  if (job.start_s >= 0 && job.end_s >= 0 && job.end_s < job.start_s) {
    throw UsageError{"--end " + formatNumber(job.end_s) + " s comes before --start " + formatNumber(job.start_s) + " s"};
  }
  job.font_path = defaultFontPath();
  job.mesh_path = shippedMeshPath();  // --from: a recorded run does not name its mesh yet (issue 18)

  std::vector<RecordedRun> runs;
  if (const auto from = a.value("from")) {
    if (!a.positional().empty() || a.has("compare")) throw UsageError{"--from takes no SCENE and no --compare"};
    // A recorded run is drawn as it was flown: what would change the flight is refused, not ignored.
    for (const char* flight : {"case", "seed", "strategy", "strategies", "rate", "latency", "nav"}) {
      if (a.has(flight)) throw UsageError{std::string("--from draws a recorded run; --") + flight + " would fly another"};
    }
    runs.push_back(loadRecordedRun(*from));
    if (runs.back().vehicle_named) {
      if (runs.back().mesh_path.empty()) {
        throw UsageError{*from + ": the recorded vehicle has no <mesh>: a video draws the capsule's own surface"};
      }
      job.mesh_path = runs.back().mesh_path;
      job.mesh_placement = runs.back().mesh_placement;
    } else {  // a run folder from before summary.json named its vehicle
      logWarning(*from + "/summary.json names no vehicle: drawn with the shipped capsule");
    }
  } else {
    if (a.positional().size() != 1) throw UsageError{"needs exactly one SCENE (or --from RUN_DIR)"};
    ScenarioSpec scene = readScenario(a.positional()[0]);
    std::uint64_t seed = a.unsignedValue("seed", 1);
    const std::string title = scene.title;
    std::string case_text;
    if (a.has("case")) {
      const auto index = static_cast<unsigned long long>(a.boundedValue("case", 0, 0, 9999999));
      scene = mc::disperse(scene, seed, index, nullptr);
      seed = mc::caseSeed(seed, index);
      case_text = std::to_string(index);
    }
    job.mesh_path = meshPathFor(scene);
    job.mesh_placement = scene.vehicle.mesh_placement;
    std::vector<std::string> strategies;
    if (a.has("compare")) {
      if (!a.has("strategies")) throw UsageError{"--compare needs --strategies A,B"};
      if (a.has("strategy")) throw UsageError{"--compare takes --strategies A,B, not --strategy"};
      strategies = twoStrategies(*a.value("strategies"));
    } else if (a.has("strategies")) {
      throw UsageError{"--strategies is for --compare; one run takes --strategy"};
    }
    applyRunOverrides(a, scene);
    if (strategies.empty()) strategies.push_back(scene.release.strategy);
    const Model model = buildModel(scene);
    for (const std::string& s : strategies) {
      Model flown = model;
      flown.scene.release.strategy = s;
      std::cout << "render: flying " << title << (case_text.empty() ? "" : ", case " + case_text) << " with " << s << "\n";
      runs.push_back(flyForRender(flown, seed, title, case_text));
    }
  }
  ProgressBar bar("render", "frames", a.has("quiet"));
  job.progress = [&bar](long done, long total) { bar.update(done, total); };
  const VideoReport r = renderVideo(runs, job);
  bar.finish();
  const double frames = static_cast<double>(r.frames);
  std::cout << "render: " << (r.frames == 1 ? "a still" : std::to_string(r.frames) + " frames") << " of " << job.width
            << "x" << job.height
            << (r.frames == 1 ? ", t = " + peopleNumber(r.start_s) + " s\n"
                              : " at " + std::to_string(job.fps) + " fps, t = " + peopleNumber(r.start_s) + " to " +
                                    peopleNumber(r.end_s) + " s (" + peopleNumber(std::round(frames / job.fps * 10) / 10) +
                                    " s of video)\n")
            << "  drawing " << peopleNumber(std::round(frames / std::max(r.render_s, 1e-9) * 10) / 10) << " frames/s ("
            << antialiasingName(job.antialiasing) << ")"
            << (job.out.empty() ? "" : ", encoding " + peopleNumber(std::round(frames / std::max(r.encode_s, 1e-9) * 10) / 10) + " frames/s")
            << (job.frames_dir.empty() ? "" : ", PNG " + peopleNumber(std::round(frames / std::max(r.png_s, 1e-9) * 10) / 10) + " frames/s")
            << "\n";
  if (!job.out.empty()) std::cout << "  wrote " << job.out << "\n";
  if (!job.frames_dir.empty()) std::cout << "  wrote " << job.frames_dir << "/frame_*.png\n";
  return 0;
}

}  // namespace chutesim::cli
