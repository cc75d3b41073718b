// The relaunch onto huge pages: when it pays (the decision alone), and through
// the real command that it happens for a large model only, changes no result
// and prints nothing twice.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/huge_page_relaunch.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::app::huge_page_tunables;
using myofem::app::huge_pages_from_dofs;
using myofem::app::relaunch_pays;
using myofem::app::tunables_with_huge_pages;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

constexpr const char* madvise_mode = "always [madvise] never\n";

std::string kernel_thp_mode() { return read_text("/sys/kernel/mm/transparent_hugepage/enabled"); }

// a box of the frog's material held at one end: 3x3x12 bricks, 2,136 DOF
std::string box_scene(const std::string& divisions) {
  return "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [" + divisions +
         "]\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.45\ndensity = 1.04\n"
         "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[[fixed]]\nnset = \"ZMIN\"\n[damping]\nmass = 2.0\n"
         "stiffness = 3e-4\n[simulation]\nduration = 0.01\noutput_interval = 0.005\nrtol = 1e-4\natol = 1e-6\n";
}

const char* relaunched = "process.relaunched_with_huge_pages";

}  // namespace

TEST(HugePageRelaunch, PaysForLargeModelsOnAMadviseKernelOnly) {
  EXPECT_TRUE(relaunch_pays(huge_pages_from_dofs, nullptr, nullptr, madvise_mode));
  EXPECT_FALSE(relaunch_pays(huge_pages_from_dofs - 1, nullptr, nullptr, madvise_mode));
  // every mapping is on huge pages already, or none can be
  EXPECT_FALSE(relaunch_pays(30000, nullptr, nullptr, "[always] madvise never\n"));
  EXPECT_FALSE(relaunch_pays(30000, nullptr, nullptr, "always madvise [never]\n"));
  EXPECT_FALSE(relaunch_pays(30000, nullptr, nullptr, ""));  // no sysfs file
  // the user turned it off, or chose the tunable already (either way)
  EXPECT_FALSE(relaunch_pays(30000, nullptr, "0", madvise_mode));
  EXPECT_TRUE(relaunch_pays(30000, nullptr, "1", madvise_mode));
  EXPECT_FALSE(relaunch_pays(30000, "glibc.malloc.hugetlb=0", nullptr, madvise_mode));
  EXPECT_FALSE(relaunch_pays(30000, "glibc.malloc.tcache_count=0:glibc.malloc.hugetlb=1", nullptr, madvise_mode));
  EXPECT_TRUE(relaunch_pays(30000, "glibc.malloc.tcache_count=0", nullptr, madvise_mode));
}

TEST(HugePageRelaunch, AppendsToTheUsersTunables) {
  EXPECT_EQ(tunables_with_huge_pages(nullptr), std::string(huge_page_tunables));
  EXPECT_EQ(tunables_with_huge_pages(""), std::string(huge_page_tunables));
  EXPECT_EQ(tunables_with_huge_pages("glibc.malloc.tcache_count=0"),
            "glibc.malloc.tcache_count=0:" + std::string(huge_page_tunables));
}

// The large model relaunches (where the kernel gives huge pages on request),
// the small one does not; the CSV is the same bits with and without; the
// log line is written once.
TEST(HugePageRelaunch, LargeModelRelaunchesWithTheSameResults) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("huge_pages_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "large.toml") << box_scene("3, 3, 12");
  std::ofstream(dir / "small.toml") << box_scene("1, 1, 4");
  const bool madvise_kernel = kernel_thp_mode().find("[madvise]") != std::string::npos;

  const auto run = [&](const std::string& scene, const std::string& csv, const std::string& environment) {
    const auto r = run_myofem("simulate '" + (dir / scene).string() + "' --csv '" + (dir / csv).string() + "' --profile",
                              dir.string(), environment);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.err;
  };
  const std::string large = run("large.toml", "large.csv", "");
  EXPECT_EQ(large.find(relaunched) != std::string::npos, madvise_kernel) << large;
  EXPECT_EQ(large.find(relaunched), large.rfind(relaunched)) << "one profile report, not two";
  const std::string off = run("large.toml", "large_off.csv", "MYOFEM_HUGE_PAGES=0");
  EXPECT_EQ(off.find(relaunched), std::string::npos) << off;
  const std::string user_choice = run("large.toml", "large_user.csv", "GLIBC_TUNABLES=glibc.malloc.hugetlb=0");
  EXPECT_EQ(user_choice.find(relaunched), std::string::npos) << user_choice;
  const std::string small = run("small.toml", "small.csv", "");
  EXPECT_EQ(small.find(relaunched), std::string::npos) << small;

  const std::string csv = read_text((dir / "large.csv").string());
  EXPECT_GT(csv.size(), 40u);
  EXPECT_EQ(csv, read_text((dir / "large_off.csv").string()));
  EXPECT_EQ(csv, read_text((dir / "large_user.csv").string()));

  // `static` logs a line before it writes: once, however it ran
  const auto statics = run_myofem("static '" + (dir / "large.toml").string() + "' --csv '" + (dir / "s.csv").string() + "'",
                                  dir.string());
  EXPECT_EQ(statics.exit_code, 0) << statics.err;
  EXPECT_EQ(statics.err.find("static: "), statics.err.rfind("static: ")) << statics.err;
  fs::remove_all(dir);
}
