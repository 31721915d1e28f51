#pragma once
// A VideoEncoder fed from its own thread (issue 19): write() copies the frame and returns as soon as
// the writer thread has taken the one before, so ffmpeg is fed one frame while the next is drawn.
// At most one frame waits (memory stays two frames); an error of the writer (ffmpeg gone) comes out
// of the next write() or of finish(), naming the file as VideoEncoder's do.
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/video_encoder.h"

namespace chutesim::render {

class QueuedVideoEncoder {
 public:
  // Starts ffmpeg (as VideoEncoder: std::invalid_argument, std::runtime_error) and the writer.
  QueuedVideoEncoder(const std::string& path, int width, int height, int fps);
  ~QueuedVideoEncoder();  // finishes if finish() was not called (errors are then only logged)
  QueuedVideoEncoder(const QueuedVideoEncoder&) = delete;
  QueuedVideoEncoder& operator=(const QueuedVideoEncoder&) = delete;

  // One frame, width x height RGBA8, top row first; waits only while the frame before has not
  // been taken. Throws what an earlier write threw.
  void write(const std::uint8_t* rgba);
  // Writes the frame waiting, closes the stream and waits for ffmpeg; throws on any failure.
  void finish();
  long frames() const { return m_encoder.frames(); }  // after finish()

 private:
  void writerLoop();
  VideoEncoder m_encoder;
  std::size_t m_frame_bytes;
  std::vector<std::uint8_t> m_waiting;  // the frame handed over, not yet taken by the writer
  bool m_has_waiting = false, m_closing = false;
  std::exception_ptr m_error;
  std::mutex m_mutex;
  std::condition_variable m_changed;
  std::thread m_writer;  // last: started once everything it reads exists
};

}  // namespace chutesim::render
