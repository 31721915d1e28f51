#pragma once
// What `chutesim render` does between the command line and the renderer: fly a case (or read a
// recorded one) into snapshots and a label, pick the snapshot of every video frame on a common
// clock, draw one or two views side by side, and encode (and optionally save PNGs of) the frames.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cli/antialias_option.h"
#include "render/run_label.h"
#include "snapshot/snapshot.h"
#include "sim/model.h"

namespace chutesim::cli {

struct RecordedRun {
  std::vector<Snapshot> snapshots;  // in time order
  render::RunLabel label;
  bool vehicle_named = false;       // a recorded run's summary.json names its vehicle (since 0.3)
  std::string mesh_path;            // ... and its mesh, empty for a vehicle without one
  MeshPlacement mesh_placement;
};

// Flies `model` (its release strategy; the oracle as its best release) with snapshots at the
// executive's default rate (RunOptions::snapshot_every). A case that fails numerically is rendered
// up to its fault, which is said on stderr.
RecordedRun flyForRender(const Model& model, std::uint64_t seed, const std::string& title,
                         const std::string& case_text = "");
// A run folder written by `chutesim run --snapshots`: snapshots.csv, summary.json, events.csv.
RecordedRun loadRecordedRun(const std::string& dir);

// The HUD's font: CHUTESIM_FONT, else Debian's DejaVu Sans (fonts-dejavu-core).
std::string defaultFontPath();

// The capsule mesh of a scene: its <mesh>; an InputError at the vehicle when it has none.
std::string meshPathFor(const ScenarioSpec& scene);
// The shipped capsule's mesh (assets/mesh/capsule.obj), for a recorded run, which does not name its own.
std::string shippedMeshPath();

struct VideoJob {
  std::string out;          // .mp4, or empty for PNG frames only
  std::string frames_dir;   // PNG per frame when not empty
  int width = 1280, height = 720, fps = 30;
  std::string camera = "chase";   // chase, side, wide, canopies (render::kCameraModeNames)
  double start_s = -1, end_s = -1;  // negative: around the release (see renderVideo)
  std::string mesh_path, font_path;
  MeshPlacement mesh_placement;  // <mesh>'s unit, scale, axes and offset
  double distance_m = 0;         // --distance: the camera's, when positive (else by mode, in capsule radii)
  Antialiasing antialiasing;     // the edge pass by default
  std::function<void(long done, long total)> progress;  // after each frame (may be empty)
};

struct VideoReport {
  long frames = 0;
  double start_s = 0, end_s = 0;
  double render_s = 0;   // drawing and reading back the frames
  double encode_s = 0;   // handing them to ffmpeg and waiting for it
  double png_s = 0;
};

// Renders the runs side by side (one or two) on a common clock. Without a time range it shows from
// 4 s before the first window opens to 12 s after the last release (or the runs' end).
VideoReport renderVideo(const std::vector<RecordedRun>& runs, const VideoJob& job);

}  // namespace chutesim::cli
