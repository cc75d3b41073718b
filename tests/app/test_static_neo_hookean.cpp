// `myofem static` on a neo-Hookean scene, through the real command, equals
// CalculiX (*HYPERELASTIC, NEO HOOKE; *STEP, NLGEOM) on the same deck: a
// 1 x 1 x 4-brick bar clamped at one end under a tip load that turns its tip
// face by 34 degrees (tests/data/ccx_hyperelastic, from
// tools/ccx_hyperelastic_reference.py). Agreement to 1e-5 of the largest
// displacement; the corotational model lands near it.

#include <gtest/gtest.h>

#include <fstream>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

/// Largest nodal difference from CalculiX over the largest CalculiX displacement.
double difference_from_ccx(const std::string& model) {
  const std::string scene = ::testing::TempDir() + "/bar_" + model + "_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(scene) << "[mesh]\nfile = \"" << MYOFEM_TEST_DATA_DIR << "/ccx_hyperelastic/bar_mesh.inp\"\n"
                       << "[material]\nmodel = \"" << model
                       << "\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.45\ndensity = 1.0\n"
                       << "[[fixed]]\nnset = \"FIX\"\n[[nodal_load]]\nnset = \"TIP\"\nforce = [-1.0, 0.3, 0.0]\n";
  const std::string csv = ::testing::TempDir() + "/bar_" + model + "_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string header, ref_header;
  const auto ours = read_numeric_csv(csv, header);
  const auto ccx = read_numeric_csv(std::string(MYOFEM_TEST_DATA_DIR) + "/ccx_hyperelastic/bar.csv", ref_header);
  EXPECT_EQ(ours.size(), ccx.size());
  double largest = 0.0, difference = 0.0;
  for (std::size_t n = 0; n < std::min(ours.size(), ccx.size()); ++n) {
    EXPECT_EQ(ours[n][0], ccx[n][0]);  // the same node ids, in the same order
    for (int d = 0; d < 3; ++d) {
      largest = std::max(largest, std::abs(ccx[n][1 + d]));
      difference = std::max(difference, std::abs(ours[n][4 + d] - ccx[n][1 + d]));
    }
  }
  std::printf("%s: largest displacement %.4f cm, difference from CalculiX %.3g of it\n", model.c_str(), largest,
              difference / largest);
  return difference / largest;
}

}  // namespace

TEST(StaticNeoHookean, BarUnderLargeTipLoadEqualsCalculix) { EXPECT_LT(difference_from_ccx("neo_hookean"), 1e-5); }

TEST(StaticNeoHookean, CorotationalIsCloseAtThisStrain) { EXPECT_LT(difference_from_ccx("corotational"), 2e-2); }
