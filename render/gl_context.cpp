#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

#include "render/fp_environment_guard.h"

namespace chutesim::render {

struct GlContext::Handle {
  OSMesaContext context = nullptr;
};

GlContext::GlContext(int width, int height)
    : m_handle(std::make_unique<Handle>()),
      m_width(width),
      m_height(height),
      m_buffer(static_cast<std::size_t>(width > 0 ? width : 0) * static_cast<std::size_t>(height > 0 ? height : 0) * 4,
               0) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    throw std::runtime_error("cannot create the OSMesa context: frame size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is out of range (1..8192)");
  }
  FpEnvironmentGuard fp;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  m_handle->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (m_handle->context == nullptr) {
    throw std::runtime_error(
        "cannot create the OSMesa context: OSMesaCreateContextAttribs failed for a 3.3 core profile "
        "(is libOSMesa from Mesa >= 12 installed, and linked before any libGL?)");
  }
  makeCurrent();
}

GlContext::~GlContext() {
  if (m_handle && m_handle->context) {
    FpEnvironmentGuard fp;
    OSMesaDestroyContext(m_handle->context);
  }
}

void GlContext::makeCurrent() {
  if (!OSMesaMakeCurrent(m_handle->context, m_buffer.data(), GL_UNSIGNED_BYTE, m_width, m_height)) {
    throw std::runtime_error("cannot make the OSMesa context current");
  }
}

std::string GlContext::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

}  // namespace chutesim::render
