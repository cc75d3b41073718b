// A stand-in libOSMesa for test_osmesa_loading.cpp: it loads, exports
// OSMesaGetProcAddress and nothing else, and knows no function, so myofem
// finds its first GL entry point missing.

using AnyFunction = void (*)();

extern "C" AnyFunction OSMesaGetProcAddress(const char*) { return nullptr; }
