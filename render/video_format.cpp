#include "render/video_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

namespace chutesim::render {
namespace {

// H.264 at ultrafast: x264 runs beside the renderer on the same 2 cores, and at veryfast it took
// 18 % of them (perf), leaving the render below real time; ultrafast at crf 20 is 2.4 MB per 10 s
// of 720p. 4:2:0 for every player.
std::vector<std::string> h264() { return {"-c:v", "libx264", "-preset", "ultrafast", "-crf", "20", "-pix_fmt", "yuv420p"}; }

const std::array<VideoFormat, 4>& formats() {
  static const std::array<VideoFormat, 4> kFormats = {{
      // faststart: the index first, so a browser plays the file while it loads.
      {".mp4", "mp4", [] { auto c = h264(); c.insert(c.end(), {"-movflags", "+faststart"}); return c; }()},
      {".mkv", "matroska", h264()},
      {".mov", "mov", [] { auto c = h264(); c.insert(c.end(), {"-movflags", "+faststart"}); return c; }()},
      // VP9 in real-time mode (the fastest libvpx speed), constant quality.
      {".webm", "webm", {"-c:v", "libvpx-vp9", "-deadline", "realtime", "-cpu-used", "8", "-row-mt", "1", "-crf", "32",
                         "-b:v", "0", "-pix_fmt", "yuv420p"}},
  }};
  return kFormats;
}

}  // namespace

const VideoFormat* videoFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const VideoFormat& f : formats()) {
    if (f.extension == ext) return &f;
  }
  return nullptr;
}

std::string videoExtensions() { return ".mp4, .mkv, .mov or .webm"; }

}  // namespace chutesim::render
