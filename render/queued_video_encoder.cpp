#include "render/queued_video_encoder.h"

#include <iostream>
#include <stdexcept>

namespace chutesim::render {

QueuedVideoEncoder::QueuedVideoEncoder(const std::string& path, int width, int height, int fps)
    : m_encoder(path, width, height, fps),
      m_frame_bytes(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4),
      m_writer([this] { writerLoop(); }) {}

QueuedVideoEncoder::~QueuedVideoEncoder() {
  if (!m_writer.joinable()) return;
  try {
    finish();
  } catch (const std::exception& e) {
    std::cerr << "video: " << e.what() << "\n";
  }
}

void QueuedVideoEncoder::writerLoop() {
  std::vector<std::uint8_t> frame;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(m_mutex);
      m_changed.wait(lock, [this] { return m_has_waiting || m_closing; });
      if (!m_has_waiting) return;  // closing, nothing left
      frame.swap(m_waiting);
      m_has_waiting = false;
    }
    m_changed.notify_all();  // the slot is free for the next frame
    try {
      m_encoder.write(frame.data());
    } catch (...) {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_error = std::current_exception();
      m_closing = true;
      m_changed.notify_all();
      return;
    }
  }
}

void QueuedVideoEncoder::write(const std::uint8_t* rgba) {
  std::unique_lock<std::mutex> lock(m_mutex);
  m_changed.wait(lock, [this] { return !m_has_waiting || m_error; });
  if (m_error) std::rethrow_exception(m_error);
  if (m_closing) throw std::logic_error("video: write after finish");
  m_waiting.assign(rgba, rgba + m_frame_bytes);
  m_has_waiting = true;
  lock.unlock();
  m_changed.notify_all();
}

void QueuedVideoEncoder::finish() {
  if (m_writer.joinable()) {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_closing = true;
    }
    m_changed.notify_all();
    m_writer.join();
  }
  if (m_error) {
    const std::exception_ptr error = m_error;
    m_error = nullptr;
    try {
      m_encoder.finish();  // reap ffmpeg; its own failure is the lesser news
    } catch (const std::exception&) {
    }
    std::rethrow_exception(error);
  }
  m_encoder.finish();
}

}  // namespace chutesim::render
