#include "render/osmesa_library.hpp"

#include <dlfcn.h>

#include <string>

#include "render/gl_api.hpp"
#include "render/render_error.hpp"

#ifndef MYOFEM_OSMESA_SONAME
#error "MYOFEM_OSMESA_SONAME (the SONAME of libOSMesa, set by src/render/CMakeLists.txt) is not defined"
#endif

namespace myofem::render {

GlEntryPoints gl_entry_points;

namespace {

using AnyFunction = void (*)();

/// The dlopen handle of libOSMesa. RTLD_NODELETE: dlclose (at exit, when the
/// static below goes) drops the reference but leaves Mesa mapped, so a
/// context or GL handle destroyed later in static destruction still finds
/// its code, and Mesa's and LLVM's global state (llvmpipe's threads, atexit
/// handlers) is never torn down under them; Mesa is not written to be
/// unloaded. RTLD_LOCAL: its GL symbols stay out of the global scope.
class OsMesaLibrary {
 public:
  OsMesaLibrary() : m_handle(dlopen(MYOFEM_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE)) {
    if (m_handle == nullptr) {
      const char* why = dlerror();
      throw RenderError(std::string("cannot load " MYOFEM_OSMESA_SONAME ": ") +
                        (why != nullptr ? why : "no reason given"));
    }
    try {
      resolve_entry_points();
    } catch (...) {
      dlclose(m_handle);
      throw;
    }
  }
  ~OsMesaLibrary() { dlclose(m_handle); }
  OsMesaLibrary(const OsMesaLibrary&) = delete;
  OsMesaLibrary& operator=(const OsMesaLibrary&) = delete;

 private:
  // The library's own exported symbols first: OSMesaGetProcAddress hands out
  // a dispatch stub for any "gl..." name, known or not, so it would hide a
  // missing entry point. It remains the way to GL functions that libOSMesa
  // does not export (the GL 4.5 ones, see gl_api.hpp).
  void resolve_entry_points() {
    const auto exported = [this](const char* name) { return reinterpret_cast<AnyFunction>(dlsym(m_handle, name)); };
    const auto get_proc_address = reinterpret_cast<decltype(&::OSMesaGetProcAddress)>(exported("OSMesaGetProcAddress"));
    if (get_proc_address == nullptr) throw missing("OSMesaGetProcAddress");
    GlEntryPoints table;
    const char* absent = table.resolve([&](const char* name) {
      const AnyFunction function = exported(name);
      if (function != nullptr || name[0] != 'g') return function;
      return reinterpret_cast<AnyFunction>(get_proc_address(name));
    });
    if (absent != nullptr) throw missing(absent);
    // published only whole, so a failed load leaves the table empty
    gl_entry_points = table;
  }

  static RenderError missing(const char* name) {
    return RenderError(std::string(MYOFEM_OSMESA_SONAME " has no entry point ") + name);
  }

  void* m_handle;
};

}  // namespace

void load_osmesa() {
  // a constructor that throws leaves the static uninitialised: the next call retries
  static const OsMesaLibrary library;
}

}  // namespace myofem::render
