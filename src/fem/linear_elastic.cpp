#include "fem/linear_elastic.hpp"

namespace myofem::fem {

Lame lame_parameters(double youngs_modulus, double poisson_ratio) {
  const double nu = poisson_ratio;
  return {youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
          youngs_modulus / (2.0 * (1.0 + nu))};
}

ElasticityMatrix isotropic_elasticity(double youngs_modulus, double poisson_ratio) {
  const Lame lame = lame_parameters(youngs_modulus, poisson_ratio);
  ElasticityMatrix d = ElasticityMatrix::Zero();
  d.topLeftCorner<3, 3>().setConstant(lame.lambda);
  d.topLeftCorner<3, 3>().diagonal().array() += 2.0 * lame.mu;
  d.bottomRightCorner<3, 3>().diagonal().setConstant(lame.mu);
  return d;
}

}  // namespace myofem::fem
