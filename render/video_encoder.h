#pragma once
// Video through ffmpeg, in the container of the output's extension (video_format.h): raw RGBA frames are written to its standard input. ffmpeg is
// started from an argument vector (posix_spawn), never through a shell, and the output is named to
// it as "file:<absolute path>", so no file name (spaces, quotes, ';', a leading '-', a colon) can
// run a command or be read as an option or another protocol.
#include <cstdint>
#include <string>
#include <sys/types.h>

namespace chutesim::render {

class VideoEncoder {
 public:
  // Starts ffmpeg; throws std::runtime_error if it cannot be started.
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();  // finishes if finish() was not called (errors are then only logged)
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame: width x height RGBA8 pixels, top row first. Throws std::runtime_error if ffmpeg has
  // stopped taking frames.
  void write(const std::uint8_t* rgba);
  // Closes the stream and waits for ffmpeg; throws std::runtime_error if it failed.
  void finish();
  long frames() const { return m_frames; }

 private:
  std::string m_path;
  int m_width, m_height;
  int m_pipe = -1;   // write end of ffmpeg's standard input
  pid_t m_pid = -1;
  long m_frames = 0;
};

}  // namespace chutesim::render
