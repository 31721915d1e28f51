#pragma once
// An offscreen OpenGL 3.3 core-profile context (OSMesa, llvmpipe): no window, no GPU. It owns the
// RGBA8 buffer OSMesa renders framebuffer 0 into (bottom-up rows, as GL stores them).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace chutesim::render {

class GlContext {
 public:
  // Creates the context and makes it current; failure is a std::runtime_error saying why.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds this context (and its buffer) to the calling thread.
  void makeCurrent();

  int width() const { return m_width; }
  int height() const { return m_height; }
  // Framebuffer 0 as OSMesa wrote it: width * height * 4 bytes, bottom row first.
  const std::vector<std::uint8_t>& buffer() const { return m_buffer; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;

 private:
  struct Handle;
  std::unique_ptr<Handle> m_handle;
  int m_width;
  int m_height;
  std::vector<std::uint8_t> m_buffer;
};

}  // namespace chutesim::render
