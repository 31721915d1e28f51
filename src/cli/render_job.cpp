#include "cli/render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

#include "cli/arguments.h"
#include "cli/data_folder.h"
#include "core/csv_reader.h"
#include "core/input_error.h"
#include "core/json_file.h"
#include "core/number_format.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/queued_video_encoder.h"
#include "sim/oracle.h"
#include "sim/simulation.h"
#include "sim/snapshot_file.h"

namespace chutesim::cli {
namespace {

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

std::string defaultFontPath() {
  if (const char* env = std::getenv("CHUTESIM_FONT")) return env;
  return render::kDefaultFontPath;
}

std::string meshPathFor(const ScenarioSpec& scene) {
  // A vehicle without a mesh is not drawn as the shipped capsule (issue 18: it would be another
  // vehicle's picture).
  if (scene.vehicle.mesh.empty()) {
    throw InputError(scene.vehicle.loc, "<vehicle>: no <mesh>: a video draws the capsule's own surface, and this vehicle has none");
  }
  return scene.vehicle.mesh;
}

std::string shippedMeshPath() { return dataPath("assets/mesh/capsule.obj"); }

// The dial's green band: the total AoA between the hang under the drogues and the free-flight trim
// (heat shield forward), or 2.5 deg either side of the trim without drogues.
void setTrimBand(render::RunLabel& label, double trim_alpha_deg, double hang_alpha_deg) {
  const auto total = [](double alpha_deg) { return 180.0 - std::abs(180.0 - std::fmod(alpha_deg + 360.0, 360.0)); };
  if (!std::isfinite(trim_alpha_deg)) return;
  const double trim = total(trim_alpha_deg);
  const double hang = std::isfinite(hang_alpha_deg) ? total(hang_alpha_deg) : trim;
  label.trim_band_low_deg = std::min(trim, hang) - (hang == trim ? 2.5 : 0.0);
  label.trim_band_high_deg = std::min(180.0, std::max(trim, hang) + (hang == trim ? 2.5 : 0.0));
}

RecordedRun flyForRender(const Model& model, std::uint64_t seed, const std::string& title, const std::string& case_text) {
  RunOptions options;
  options.seed = seed;
  if (model.scene.release.strategy == "oracle") {
    const OracleResult oracle = runOracle(model, seed, model.scene.release.oracle_grid_s);
    if (oracle.best < 0) throw std::runtime_error("oracle: no trial completed");
    options.release_offset_s = oracle.best_offset_s;
  }
  SnapshotRecorder memory;
  options.snapshots = &memory;
  const CaseResult r = Simulation(model, options).run();
  if (r.outcome != Outcome::kCompleted) std::cerr << "render: " << title << ": " << r.diagnostic << "; rendered up to there\n";
  RecordedRun out;
  out.snapshots = memory.take();
  out.label.strategy = model.scene.release.strategy;
  out.label.title = title;
  out.label.case_text = case_text;
  out.label.release_time_s = r.release_time_s;
  out.label.window_open_time_s = r.window_open_time_s;
  out.label.window_close_time_s = r.window_open_time_s >= 0 ? r.window_open_time_s + model.scene.sequence.window.length_s : -1;
  setTrimBand(out.label, model.derived.trim_alpha_deg, model.derived.drogues > 0 ? model.derived.hang_alpha_deg : NAN);
  return out;
}

RecordedRun loadRecordedRun(const std::string& dir) {
  RecordedRun out;
  const std::string summary = (fs::path(dir) / "summary.json").string();
  const Json f = readJsonFile(summary, "run summary");
  out.snapshots = readSnapshots((fs::path(dir) / "snapshots.csv").string());
  if (out.snapshots.empty()) throw std::runtime_error(dir + "/snapshots.csv holds no snapshot");
  out.label.strategy = f.contains("strategy") ? jsonStringField(f, "strategy", summary) : "?";
  out.label.title = f.contains("scene") ? fs::path(jsonStringField(f, "scene", summary)).filename().string() : dir;
  // A run that never released (or never opened its window) has null there: no marker is drawn.
  out.label.release_time_s = jsonNumberField(f, "release_time_s", summary, true);
  out.label.window_open_time_s = jsonNumberField(f, "window_open_time_s", summary, true);
  if (!std::isfinite(out.label.release_time_s)) out.label.release_time_s = -1;
  if (!std::isfinite(out.label.window_open_time_s)) out.label.window_open_time_s = -1;
  if (f.contains("vehicle") && f["vehicle"].is_object()) {
    const Json& v = f["vehicle"];
    const std::string where = summary + ": vehicle";
    out.vehicle_named = true;
    setTrimBand(out.label, jsonNumberField(v, "trim_alpha_deg", where, true), jsonNumberField(v, "hang_alpha_deg", where, true));
    out.mesh_path = v.contains("mesh_file") ? jsonStringField(v, "mesh_file", where) : "";
    MeshPlacement& place = out.mesh_placement;
    place.unit_m = jsonNumberField(v, "mesh_unit_m", where);
    place.scale = jsonNumberField(v, "mesh_scale", where);
    const std::string wrong = parseMeshAxes(jsonStringField(v, "mesh_axes", where), place.axes);
    if (!wrong.empty()) throw std::runtime_error(where + ": mesh_axes: " + wrong);
    if (!v.contains("mesh_offset_m") || !v["mesh_offset_m"].is_array() || v["mesh_offset_m"].size() != 3) {
      throw std::runtime_error(where + ": mesh_offset_m is not three numbers");
    }
    for (int i = 0; i < 3; ++i) {
      if (!v["mesh_offset_m"][static_cast<size_t>(i)].is_number()) throw std::runtime_error(where + ": mesh_offset_m is not three numbers");
      place.offset_m[i] = v["mesh_offset_m"][static_cast<size_t>(i)].get<double>();
    }
  }
  // The window's close is an event of the run.
  const std::string events = (fs::path(dir) / "events.csv").string();
  if (fs::exists(events)) {
    CsvReader in(events, "events file");
    if (in.next()) in.takeHeader();
    while (in.next()) {
      if (in.size() >= 2 && in.field(1) == "window_close") out.label.window_close_time_s = in.number(0);
    }
  }
  return out;
}

VideoReport renderVideo(const std::vector<RecordedRun>& runs, const VideoJob& job) {
  if (runs.empty() || runs.size() > 2) throw std::invalid_argument("renderVideo: one or two runs");
  VideoReport report;
  for (const RecordedRun& r : runs) {
    if (r.snapshots.empty()) throw std::runtime_error("a run without snapshots");
  }
  // The common clock: by default from 4 s before the first window to 12 s after the last release.
  double first = runs.front().snapshots.front().t_s, last = runs.front().snapshots.back().t_s;
  double from = 1e300, to = -1e300;
  for (const RecordedRun& r : runs) {
    first = std::max(first, r.snapshots.front().t_s);
    last = std::min(last, r.snapshots.back().t_s);
    from = std::min(from, r.label.window_open_time_s >= 0 ? r.label.window_open_time_s - 4.0 : r.snapshots.front().t_s);
    to = std::max(to, r.label.release_time_s >= 0 ? r.label.release_time_s + 12.0 : r.snapshots.back().t_s);
  }
  // A range the runs never reach is refused before a frame is drawn (not a one-frame video).
  const std::string span = " (the run is recorded from " + formatNumber(first) + " to " + formatNumber(last) + " s)";
  if (job.start_s >= 0 && job.start_s > last) throw UsageError{"--start " + formatNumber(job.start_s) + " s is after the run" + span};
  if (job.end_s >= 0 && job.end_s < first) throw UsageError{"--end " + formatNumber(job.end_s) + " s is before the run" + span};
  report.start_s = std::clamp(job.start_s >= 0 ? job.start_s : from, first, last);
  report.end_s = std::clamp(job.end_s >= 0 ? job.end_s : to, report.start_s, last);
  const long frames = static_cast<long>(std::floor((report.end_s - report.start_s) * job.fps + 1e-9)) + 1;

  render::RendererAssets assets;
  assets.capsule_mesh_path = job.mesh_path;
  assets.capsule_mesh_placement = job.mesh_placement;
  assets.font_path = job.font_path;
  assets.antialias = job.antialiasing.mode;
  assets.msaa_samples = job.antialiasing.msaa_samples;
  render::Renderer renderer(job.width, job.height, assets);
  render::CameraSpec camera;
  camera.mode = render::cameraModeNamed(job.camera).value_or(render::CameraMode::kChase);  // checked by the verb
  camera.capsule_radius_m = renderer.capsuleRadius(runs.front().snapshots.front().capsule_cg_body_m);
  if (job.distance_m > 0) camera.distance_m = job.distance_m;
  // One riser colour scale for every view, from the largest tension any of them shows.
  double peak_N = 0;
  for (const RecordedRun& r : runs) {
    for (const Snapshot& s : r.snapshots) {
      for (const RiserSnapshot& riser : s.risers) peak_N = std::max(peak_N, riser.tension_N);
    }
  }
  const double full_scale_N = render::tensionFullScale(peak_N);
  // The encoder is fed from its own thread: ffmpeg takes one frame while the next is drawn.
  std::unique_ptr<render::QueuedVideoEncoder> video;
  if (!job.out.empty()) video = std::make_unique<render::QueuedVideoEncoder>(job.out, job.width, job.height, job.fps);
  if (!job.frames_dir.empty()) fs::create_directories(job.frames_dir);

  std::vector<render::RunLabel> labels;
  for (const RecordedRun& r : runs) {
    labels.push_back(r.label);
    labels.back().tension_full_scale_N = full_scale_N;
  }
  std::vector<size_t> at(runs.size(), 0);  // each run's snapshot: the last at or before the frame's time
  const int n = static_cast<int>(runs.size());
  for (long k = 0; k < frames; ++k) {
    const double t = report.start_s + static_cast<double>(k) / job.fps;
    auto start = std::chrono::steady_clock::now();
    renderer.beginFrame();
    for (int i = 0; i < n; ++i) {
      const std::vector<Snapshot>& s = runs[static_cast<size_t>(i)].snapshots;
      size_t& j = at[static_cast<size_t>(i)];
      while (j + 1 < s.size() && s[j + 1].t_s <= t + 1e-9) ++j;
      renderer.drawView(s[j], labels[static_cast<size_t>(i)], camera, n == 1 ? renderer.fullFrame() : renderer.half(i));
    }
    const render::Image& image = renderer.endFrame();
    report.render_s += secondsSince(start);
    if (video) {
      start = std::chrono::steady_clock::now();
      video->write(image.rgba.data());
      report.encode_s += secondsSince(start);
    }
    if (!job.frames_dir.empty()) {
      start = std::chrono::steady_clock::now();
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05ld.png", k);
      render::writePng(image, (fs::path(job.frames_dir) / name).string());
      report.png_s += secondsSince(start);
    }
    ++report.frames;
    if (job.progress) job.progress(report.frames, frames);
  }
  if (video) {
    const auto start = std::chrono::steady_clock::now();
    video->finish();
    report.encode_s += secondsSince(start);
  }
  return report;
}

}  // namespace chutesim::cli
