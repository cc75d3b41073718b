// The paper's frog mesh through the real command: `myofem info` on the frog
// scene reports 56 nodes, 4 elements and 168 DOF (Chen & Zeltzer, section 4),
// and `myofem static` writes one CSV row per node with the input ids.

#include <gtest/gtest.h>

#include <regex>

#include "run_command.hpp"

using myofem::testing::run_myofem;

namespace {

long json_integer(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\"\\s*:\\s*(-?[0-9]+)"))) return -1;
  return std::stol(m[1]);
}

}  // namespace

TEST(FrogMesh, InfoReportsThePapersCounts) {
  const auto r = run_myofem(std::string("info '") + MYOFEM_SOURCE_DIR + "/scenes/frog_static.toml'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_integer(r.out, "nodes"), 56);
  EXPECT_EQ(json_integer(r.out, "elements"), 4);
  EXPECT_EQ(json_integer(r.out, "dofs"), 168);
}

// 3 s at 30 fps, both ends included (the README's 91 frames): what a farm splits
TEST(FrogMesh, InfoReportsTheClipsFrames) {
  const auto r = run_myofem(std::string("info '") + MYOFEM_SOURCE_DIR + "/scenes/frog_sag.toml'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json_integer(r.out, "frames"), 91);
  EXPECT_EQ(json_integer(r.out, "fps"), 30);
}

TEST(FrogMesh, StaticWritesEveryNode) {
  const std::string csv = ::testing::TempDir() + "/frog_static_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem(std::string("static '") + MYOFEM_SOURCE_DIR + "/scenes/frog_static.toml' --csv '" + csv + "'",
                            ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(myofem::testing::read_text(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "node,x,y,z,ux,uy,uz");
  int rows = 0;
  double min_uy = 0.0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 7u);
    EXPECT_EQ(v[0], rows);  // generated ids run 1..56
    min_uy = std::min(min_uy, v[5]);
  }
  EXPECT_EQ(rows, 56);
  EXPECT_LT(min_uy, 0.0);  // gravity is -y: it sags
}
