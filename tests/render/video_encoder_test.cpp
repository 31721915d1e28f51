// Video through ffmpeg: the file has the codec, size, frame count and duration asked for (checked
// with ffprobe), and a file name with spaces, quotes, ';', '$(...)' and a leading '-' gives exactly
// that file and runs nothing.
#include <doctest/doctest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "render/queued_video_encoder.h"
#include "render/video_encoder.h"

extern char** environ;

namespace fs = std::filesystem;
using chutesim::render::QueuedVideoEncoder;
using chutesim::render::VideoEncoder;

namespace {

// Runs a program from an argument vector and returns what it wrote to its standard output.
std::string output(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  REQUIRE(rc == 0);
  std::string out;
  char buf[4096];
  ssize_t n = 0;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status));
  return out;
}

// ffprobe's key=value lines for the first video stream.
std::map<std::string, std::string> probe(const fs::path& file) {
  const std::string text = output({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                                   "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration",
                                   "-of", "default=noprint_wrappers=1", "file:" + file.string()});
  std::map<std::string, std::string> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t eq = line.find('=');
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return out;
}

// A frame that changes over time, so the encoder has something to encode.
std::vector<std::uint8_t> frame(int w, int h, int k) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgba[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4];
      p[0] = static_cast<std::uint8_t>((x * 4 + k * 8) & 0xff);
      p[1] = static_cast<std::uint8_t>((y * 4) & 0xff);
      p[2] = static_cast<std::uint8_t>(k * 3 & 0xff);
      p[3] = 255;
    }
  }
  return rgba;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("chutesim_video_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("video: H.264 MP4 of the asked size, frame count and duration") {
  const fs::path file = scratch("plain") / "clip.mp4";
  {
    VideoEncoder video(file.string(), 96, 64, 10);
    for (int k = 0; k < 25; ++k) video.write(frame(96, 64, k).data());
    video.finish();
    CHECK(video.frames() == 25);
  }
  REQUIRE(fs::exists(file));
  const auto p = probe(file);
  CHECK(p.at("codec_name") == "h264");
  CHECK(p.at("width") == "96");
  CHECK(p.at("height") == "64");
  CHECK(p.at("pix_fmt") == "yuv420p");
  CHECK(p.at("nb_read_frames") == "25");
  CHECK(std::stod(p.at("duration")) == doctest::Approx(2.5).epsilon(0.02));  // 25 frames at 10 fps; mp4 rounding
}

TEST_CASE("video: a file name with spaces, quotes, ';', $(...) and a leading '-' is that file and runs nothing") {
  const fs::path dir = scratch("hostile name");
  const std::string name = "-x it's \"a\" clip; touch pwned $(touch pwned2) `touch pwned3`.mp4";
  const fs::path old_cwd = fs::current_path();
  fs::current_path(dir);  // a relative name, as a user would type it; anything it ran would land here
  {
    VideoEncoder video(name, 32, 32, 5);
    for (int k = 0; k < 5; ++k) video.write(frame(32, 32, k).data());
    video.finish();
  }
  fs::current_path(old_cwd);
  CHECK(fs::exists(dir / name));
  CHECK(probe(dir / name).at("nb_read_frames") == "5");
  for (const char* intruder : {"pwned", "pwned2", "pwned3"}) CHECK_FALSE(fs::exists(dir / intruder));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
}

TEST_CASE("video: bad sizes and rates are refused before ffmpeg starts") {
  CHECK_THROWS_AS(VideoEncoder("x.mp4", 33, 32, 10), std::invalid_argument);  // odd width: no 4:2:0
  CHECK_THROWS_AS(VideoEncoder("x.mp4", 0, 32, 10), std::invalid_argument);
  CHECK_THROWS_AS(VideoEncoder("x.mp4", 32, 32, 0), std::invalid_argument);
}

TEST_CASE("video: fed from its own thread, the same file as written directly, every frame in order") {
  const fs::path dir = scratch("queued");
  // x264 at one thread per encoder is deterministic: the same frames give the same bytes.
  {
    VideoEncoder direct((dir / "direct.mp4").string(), 96, 64, 10);
    QueuedVideoEncoder queued((dir / "queued.mp4").string(), 96, 64, 10);
    for (int k = 0; k < 40; ++k) {
      const std::vector<std::uint8_t> f = frame(96, 64, k);
      direct.write(f.data());
      queued.write(f.data());  // the copy is taken: f may go before the writer is done with it
    }
    direct.finish();
    queued.finish();
    CHECK(queued.frames() == 40);
  }
  CHECK(probe(dir / "queued.mp4").at("nb_read_frames") == "40");
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(dir / "queued.mp4") == bytes(dir / "direct.mp4"));
}

TEST_CASE("video: an encoder that fails on its thread says so from write or finish, naming the file") {
  // ffmpeg cannot create a file in a folder that does not exist: it exits, the pipe breaks, and
  // the writer's error must come out on the caller's thread (not a hang, not a crash).
  const fs::path file = scratch("gone") / "no such folder" / "clip.mp4";
  QueuedVideoEncoder video(file.string(), 64, 64, 10);
  const std::vector<std::uint8_t> f = frame(64, 64, 0);
  bool thrown = false;
  std::string what;
  try {
    // Enough frames to outlast the pipe's buffer whatever ffmpeg does first.
    for (int k = 0; k < 400; ++k) video.write(f.data());
    video.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    what = e.what();
  }
  CHECK(thrown);
  CHECK(what.find("clip.mp4") != std::string::npos);
}
