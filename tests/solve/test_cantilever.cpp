// Cantilever under its own weight: the 3D tip deflection converges toward
// Timoshenko beam theory, delta = q L^4 / (8 E I) + q L^2 / (2 kappa G A),
// as the mesh is refined. nu = 0 so the clamped face adds no Poisson
// constraint that beam theory does not know about.

#include <gtest/gtest.h>

#include <cstdio>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/linear_static.hpp"

using namespace myofem;

TEST(Cantilever, TipDeflectionConvergesToTimoshenko) {
  const double length = 10.0, side = 1.0, youngs = 1e6, rho = 1.0, g = 980.0;
  const double area = side * side, inertia = side * side * side * side / 12.0;
  const double shear_modulus = youngs / 2.0, kappa = 5.0 / 6.0;
  const double q = rho * g * area;  // load per length, dyne/cm
  const double timoshenko =
      q * std::pow(length, 4) / (8.0 * youngs * inertia) + q * length * length / (2.0 * kappa * shear_modulus * area);

  std::vector<double> errors;
  for (int refine : {1, 2, 4}) {
    fem::Mesh mesh = fem::generate_box({side, side, length}, {refine, refine, 4 * refine});
    std::vector<int> fixed;
    for (int n : mesh.node_sets.at("ZMIN"))
      for (int d = 0; d < 3; ++d) fixed.push_back(3 * n + d);
    const std::vector<int> tip = mesh.node_sets.at("ZMAX");
    const fem::ElasticBody body(std::move(mesh), {youngs, 0.0, rho}, fixed);
    const Eigen::VectorXd u = solve::solve_linear_static(
        body, body.body_force({-g, 0.0, 0.0}), Eigen::VectorXd::Zero(body.dofs().num_full()));
    double mean = 0.0;
    for (int n : tip) mean += u[3 * n];
    mean /= static_cast<double>(tip.size());
    errors.push_back(std::abs(-mean - timoshenko) / timoshenko);
    std::printf("cantilever %dx%dx%d bricks: tip deflection %.6f cm, Timoshenko %.6f cm, rel. error %.2e\n",
                refine, refine, 4 * refine, -mean, timoshenko, errors.back());
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 2e-4);
}
