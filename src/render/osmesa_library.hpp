#pragma once
/// @file osmesa_library.hpp
/// libOSMesa, opened with dlopen on first use rather than linked: loading it
/// (and libLLVM, which it pulls in) costs ~60 ms at every process start, and
/// only `render` and the render tests draw. OsMesaContext calls load_osmesa()
/// before its first OSMesa call.
///
/// Internal to myofem::render.

namespace myofem::render {

/// Opens libOSMesa (the SONAME found at configure time, e.g. libOSMesa.so.8)
/// once per process and fills gl_entry_points (gl_api.hpp); later calls
/// return at once. Thread-safe. Throws RenderError ("cannot load
/// libOSMesa.so.8: <dlerror>", or "libOSMesa.so.8 has no entry point glFoo")
/// when it cannot; the next call tries again.
void load_osmesa();

}  // namespace myofem::render
