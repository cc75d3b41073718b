// [reduction]'s static corrections (model/correction_loads.hpp) take each
// [[nodal_load]] set on its own, not only the loads' sum: each set's static
// response (the static solver's, in a scene of that load alone) lies in the
// reduced basis of the scene with all of them, to 1e-8; and a basis of the
// same modes without corrections misses it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frog_sag_scene.hpp"
#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "model/reduced_model.hpp"
#include "model/static_equilibrium.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

/// A linear elastic bar held at z = 0 with the given [[nodal_load]] tables.
std::string bar(const std::string& loads, const std::string& reduction) {
  return "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [1, 1, 4]\norigin = [-0.5, -0.5, 0.0]\n"
         "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.3\ndensity = 1.0\n"
         "[[fixed]]\nnset = \"ZMIN\"\n[simulation]\nduration = 0.1\n" +
         loads + reduction;
}

const std::vector<std::string> loads = {
    "[[nodal_load]]\nnset = \"ZMAX\"\nforce = [10.0, 0.0, 0.0]\n",    // bends it in x
    "[[nodal_load]]\nnset = \"YMAX\"\nforce = [0.0, 0.0, 5.0]\n",     // stretches one side
    "[[nodal_load]]\nnset = \"XMIN\"\nforce = [0.0, -3.0, 1.0]\n",    // shears another
};

/// The part of u outside the basis, relative to u (the M-orthogonal projection's remainder).
double outside(const solve::ReducedBasis& basis, const Eigen::VectorXd& u) {
  return (u - basis.vectors() * basis.coordinates_of(u)).norm() / u.norm();
}

}  // namespace

TEST(CorrectionLoads, EachNodalLoadSetsStaticResponseIsInTheBasis) {
  std::string all;
  for (const std::string& load : loads) all += load;
  for (const bool corrections : {true, false}) {
    const scene::Scene scene = scene::load_scene(testing_support::write_scene(
        "all.toml", bar(all, std::string("[reduction]\nmodes = 2\nmodal_derivatives = 0\ncorrections = ") +
                                 (corrections ? "true" : "false") + "\n")));
    const model::Model model = model::build_model(scene, scene.simulation.duration);
    const model::Dynamics dynamics(model);
    const solve::ReducedBasis& basis = dynamics.reduced()->basis();
    for (std::size_t j = 0; j < loads.size(); ++j) {
      const scene::Scene alone =
          scene::load_scene(testing_support::write_scene("load" + std::to_string(j) + ".toml", bar(loads[j], "")));
      const Eigen::VectorXd response = model::static_equilibrium(model::build_model(alone, 0.1), 0.0);
      ASSERT_GT(response.lpNorm<Eigen::Infinity>(), 1e-3) << j;
      if (corrections) {
        EXPECT_LT(outside(basis, response), 1e-8) << "load " << j;
      } else {
        EXPECT_GT(outside(basis, response), 1e-3) << "load " << j;  // two modes alone miss it
      }
    }
  }
}
