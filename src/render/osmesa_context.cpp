#include "render/osmesa_context.hpp"

#include <utility>

#include "render/gl_api.hpp"
#include "render/osmesa_library.hpp"
#include "render/render_error.hpp"

namespace myofem::render {

namespace {

// a core-profile context of the given version with no depth, stencil or
// accumulation buffers on the default framebuffer (the renderer's FBOs have their own)
OSMesaContext create_core_context(int major_version, int minor_version) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            major_version,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            minor_version,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? std::string(text) : std::string();
}

}  // namespace

OsMesaContext::OsMesaContext() : m_placeholder(4, 0) {
  load_osmesa();
  m_context = create_core_context(4, 5);
  if (m_context == nullptr) m_context = create_core_context(3, 3);
  if (m_context == nullptr) {
    throw RenderError("OSMesa: cannot create a GL 4.5 core context (nor a 3.3 core one)");
  }
  try {
    make_current();
    glGetIntegerv(GL_MAJOR_VERSION, &m_major_version);
    glGetIntegerv(GL_MINOR_VERSION, &m_minor_version);
    GLint profile_mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile_mask);
    m_core_profile = (profile_mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    m_renderer = gl_string(GL_RENDERER);
    m_version = gl_string(GL_VERSION);
    check_gl("creating the OSMesa context");
    if (m_major_version * 10 + m_minor_version < 33) {
      throw RenderError("OSMesa: context is GL " + m_version + ", need 3.3 core or later");
    }
  } catch (...) {
    destroy();
    throw;
  }
}

OsMesaContext::~OsMesaContext() { destroy(); }

OsMesaContext::OsMesaContext(OsMesaContext&& other) noexcept
    : m_context(std::exchange(other.m_context, nullptr)),
      m_placeholder(std::move(other.m_placeholder)),
      m_major_version(other.m_major_version),
      m_minor_version(other.m_minor_version),
      m_core_profile(other.m_core_profile),
      m_renderer(std::move(other.m_renderer)),
      m_version(std::move(other.m_version)) {}

OsMesaContext& OsMesaContext::operator=(OsMesaContext&& other) noexcept {
  if (this != &other) {
    destroy();
    // the placeholder's heap block moves with the vector, so OSMesa's pointer to it stays valid
    m_context = std::exchange(other.m_context, nullptr);
    m_placeholder = std::move(other.m_placeholder);
    m_major_version = other.m_major_version;
    m_minor_version = other.m_minor_version;
    m_core_profile = other.m_core_profile;
    m_renderer = std::move(other.m_renderer);
    m_version = std::move(other.m_version);
  }
  return *this;
}

void OsMesaContext::make_current() const {
  if (m_context == nullptr) throw RenderError("OSMesa: the context was moved from");
  if (is_current()) return;
  // OSMesaMakeCurrent takes a non-const buffer; the default framebuffer is never drawn to
  auto* memory = const_cast<unsigned char*>(m_placeholder.data());
  if (OSMesaMakeCurrent(m_context, memory, GL_UNSIGNED_BYTE, 1, 1) == GL_FALSE) {
    throw RenderError("OSMesa: OSMesaMakeCurrent failed");
  }
}

bool OsMesaContext::is_current() const { return m_context != nullptr && OSMesaGetCurrentContext() == m_context; }

void OsMesaContext::destroy() noexcept {
  if (m_context == nullptr) return;
  if (OSMesaGetCurrentContext() == m_context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(m_context);
  m_context = nullptr;
}

}  // namespace myofem::render
