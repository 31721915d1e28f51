#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "render/video_format.h"

extern char** environ;

namespace chutesim::render {
namespace {

void closeQuietly(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : m_path(path), m_width(width), m_height(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw std::invalid_argument("video size must be positive and even (H.264 4:2:0), got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  if (fps <= 0 || fps > 240) throw std::invalid_argument("video frame rate must be 1 to 240, got " + std::to_string(fps));
  // A broken pipe (ffmpeg gone) must be an error from write(), not a signal that ends the program.
  ::signal(SIGPIPE, SIG_IGN);
  const VideoFormat* format = videoFormatFor(path);
  if (format == nullptr) {
    throw std::invalid_argument("a video is " + videoExtensions() + " (the extension picks the container): " + path);
  }
  const std::string output = "file:" + std::filesystem::absolute(path).string();
  std::vector<std::string> args = {
      "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgba", "-s", std::to_string(width) + "x" + std::to_string(height),
      "-r", std::to_string(fps), "-i", "pipe:0"};
  args.insert(args.end(), format->codec.begin(), format->codec.end());
  args.insert(args.end(), {"-f", format->muxer, output});
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  // Close-on-exec: no other child (another encoder's ffmpeg) inherits this pipe's write end, which
  // would keep this ffmpeg from ever seeing the end of its input. dup2 onto its standard input
  // clears the flag there.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot make a pipe for ffmpeg: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  const int rc = posix_spawnp(&m_pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(rc) + " (Debian: apt-get install ffmpeg)");
  }
  m_pipe = fds[1];
}

VideoEncoder::~VideoEncoder() {
  if (m_pid < 0) return;
  try {
    finish();
  } catch (const std::exception& e) {
    std::cerr << "video: " << e.what() << "\n";
  }
}

void VideoEncoder::write(const std::uint8_t* rgba) {
  if (m_pipe < 0) throw std::logic_error("video: write after finish");
  size_t left = static_cast<size_t>(m_width) * static_cast<size_t>(m_height) * 4;
  const std::uint8_t* p = rgba;
  while (left > 0) {
    const ssize_t n = ::write(m_pipe, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closeQuietly(m_pipe);
      throw std::runtime_error("ffmpeg stopped taking frames for " + m_path + ": " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  ++m_frames;
}

void VideoEncoder::finish() {
  if (m_pid < 0) return;
  closeQuietly(m_pipe);
  int status = 0;
  pid_t r = 0;
  while ((r = ::waitpid(m_pid, &status, 0)) < 0 && errno == EINTR) {
  }
  m_pid = -1;
  if (r < 0) throw std::runtime_error(std::string("waiting for ffmpeg: ") + std::strerror(errno));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("ffmpeg failed writing " + m_path + " (exit " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
}

}  // namespace chutesim::render
