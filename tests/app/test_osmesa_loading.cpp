// libOSMesa is opened only when a frame is drawn: the dynamic loader's own
// log (LD_DEBUG=libs, on stderr) shows that `simulate` never loads it and
// that `render` does; a libOSMesa that cannot be loaded is a render error
// (exit 1, naming the library and dlerror's reason), not a failed start, and
// so is one that lacks an entry point.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "run_command.hpp"
#include "short_clip.hpp"

using myofem::testing::quoted;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

const std::string scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml";
const std::string osmesa = MYOFEM_OSMESA_SONAME;  // e.g. libOSMesa.so.8

}  // namespace

TEST(OsMesaLoading, SimulateDoesNotLoadOsMesa) {
  const ScratchDir dir("osmesa_simulate");
  const auto r = run_myofem("simulate '" + scene + "' --csv " + quoted(dir.path() / "sag.csv"), dir.path().string(),
                            "LD_DEBUG=libs");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the log is there (so its absence below means something): libc is always loaded
  ASSERT_NE(r.err.find("libc.so"), std::string::npos) << "no LD_DEBUG output:\n" << r.err;
  EXPECT_EQ(r.err.find(osmesa), std::string::npos) << "simulate loaded " << osmesa;
  EXPECT_EQ(r.err.find("libLLVM"), std::string::npos) << "simulate loaded libLLVM";
}

TEST(OsMesaLoading, RenderLoadsOsMesa) {
  const ScratchDir dir("osmesa_render");
  const auto r = run_myofem("render '" + scene + "' --frames 0:1 --size 64x36 -o " + quoted(dir.path() / "frames"),
                            dir.path().string(), "LD_DEBUG=libs");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("find library=" + osmesa), std::string::npos) << "render did not load " << osmesa;
}

TEST(OsMesaLoading, UnloadableOsMesaIsARenderError) {
  // LD_LIBRARY_PATH comes before the system's directories: a non-ELF file by
  // the library's name there makes dlopen fail
  const ScratchDir dir("osmesa_broken");
  std::ofstream(dir.path() / osmesa) << "not a shared library\n";
  const auto r = run_myofem("render '" + scene + "' --frames 0:1 --size 64x36 -o " + quoted(dir.path() / "frames"),
                            dir.path().string(), "LD_LIBRARY_PATH=" + quoted(dir.path()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: cannot load " + osmesa + ": ", 0), 0u) << r.err;
  // dlerror's reason names the file it tried
  EXPECT_NE(r.err.find((dir.path() / osmesa).string() + ": "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "frames" / "frame_0000.png"));
}

TEST(OsMesaLoading, MissingEntryPointIsARenderError) {
  // fake_osmesa.cpp: loads, but has no GL function at all
  const ScratchDir dir("osmesa_incomplete");
  const auto r = run_myofem("render '" + scene + "' --frames 0:1 --size 64x36 -o " + quoted(dir.path() / "frames"),
                            dir.path().string(), "LD_LIBRARY_PATH='" MYOFEM_FAKE_OSMESA_DIR "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // the first entry point of gl_api.hpp's list
  EXPECT_EQ(r.err, "error: " + osmesa + " has no entry point glActiveTexture\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "frames" / "frame_0000.png"));
}
