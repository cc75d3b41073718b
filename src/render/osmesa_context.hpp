#pragma once
/// @file osmesa_context.hpp
/// An off-screen OpenGL context from OSMesa (Mesa's llvmpipe rasteriser), as a
/// move-only RAII object. Rendering goes to framebuffer objects; the context's
/// own (default) framebuffer is a 1 x 1 placeholder that OSMesaMakeCurrent
/// requires. The first context opens libOSMesa (osmesa_library.hpp); myofem
/// does not link it.
///
/// A GL context is current on one thread at a time: create, use and destroy
/// it on the same thread. llvmpipe's worker threads follow LP_NUM_THREADS
/// when it is set (default: one per CPU); this class leaves it alone.

#include <string>
#include <vector>

// the handle type of <GL/osmesa.h> (typedef struct osmesa_context* OSMesaContext)
struct osmesa_context;

namespace myofem::render {

/// An OSMesa context with a GL core profile: 4.5 when Mesa grants it, else 3.3.
class OsMesaContext {
 public:
  /// Creates the context and makes it current on this thread. Throws
  /// RenderError ("cannot load libOSMesa.so.8: ...") when libOSMesa cannot be
  /// loaded, ("OSMesa: cannot create a GL 4.5 core context ...") when
  /// neither 4.5 nor 3.3 core is available, or when the context cannot be
  /// made current.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(OsMesaContext&& other) noexcept;
  OsMesaContext& operator=(OsMesaContext&& other) noexcept;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is).
  void make_current() const;
  /// Whether this context is current on the calling thread.
  bool is_current() const;

  /// The context's GL version, e.g. 4 and 5.
  int major_version() const { return m_major_version; }
  int minor_version() const { return m_minor_version; }
  /// Whether GL_CONTEXT_PROFILE_MASK says core profile.
  bool is_core_profile() const { return m_core_profile; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return m_renderer; }
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  const std::string& version() const { return m_version; }

 private:
  void destroy() noexcept;

  osmesa_context* m_context = nullptr;
  std::vector<unsigned char> m_placeholder;  ///< RGBA8 memory of the 1 x 1 default framebuffer
  int m_major_version = 0;
  int m_minor_version = 0;
  bool m_core_profile = false;
  std::string m_renderer;
  std::string m_version;
};

}  // namespace myofem::render
