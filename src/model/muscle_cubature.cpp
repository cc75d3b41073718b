#include "model/muscle_cubature.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "util/errors.hpp"

namespace myofem::model {

namespace {

/// Largest nodal displacement (over the xyz triples) of a free vector.
double largest_nodal(const Eigen::VectorXd& u) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i + 2 < u.size(); i += 3) largest = std::max(largest, u.segment<3>(i).norm());
  return std::max(largest, u.cwiseAbs().maxCoeff());
}

}  // namespace

std::vector<solve::CubatureSample> cubature_samples(const solve::ReducedBasis& basis, const Eigen::VectorXd& equilibrium,
                                                    const std::optional<Eigen::VectorXd>& active_equilibrium,
                                                    const solve::ElementRemainder& relaxed,
                                                    const solve::ElementRemainder& active) {
  const Eigen::Index r = basis.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r);
  const Eigen::VectorXd sag = basis.coordinates_of(equilibrium);
  std::vector<Eigen::VectorXd> states{zero, 0.5 * sag, sag, 1.25 * sag};
  std::vector<Eigen::VectorXd> centres{sag};
  if (active_equilibrium) {
    const Eigen::VectorXd pulled = basis.coordinates_of(*active_equilibrium);
    for (double s : {0.5, 1.0, 1.2}) states.push_back(sag + s * (pulled - sag));
    centres.push_back(pulled);
  }
  const double omega =
      basis.mode_omega2.size() > 0 ? std::sqrt(std::max(basis.mode_omega2.minCoeff(), 0.0)) : 0.0;
  std::vector<solve::CubatureSample> samples;
  for (const Eigen::VectorXd& q : states)
    for (const solve::ElementRemainder* remainder : {&relaxed, &active}) samples.push_back({remainder, 0.0, q, zero});
  // the fall from rest and its rebound: through the middle of the swing at omega times its amplitude
  for (double s : {0.5, 1.0})
    for (double direction : {1.0, -1.0})
      for (const solve::ElementRemainder* remainder : {&relaxed, &active})
        samples.push_back({remainder, 0.0, s * sag, direction * omega * sag});

  // the step responses of the linearised model from rest to the sag (relaxed) and on from the sag to the
  // equilibrium at full activation (active): each mode i of the basis swings as (1 - cos omega_i t), its
  // rate omega_i sin omega_i t, the rest of the basis with the lowest mode; over one period of the lowest mode
  if (omega > 0.0) {
    auto step_responses = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to, const solve::ElementRemainder& remainder) {
      const Eigen::VectorXd jump = to - from;
      constexpr int count = 8;
      for (int k = 1; k <= count; ++k) {
        const double t = 2.0 * M_PI / omega * k / (count + 1.0);
        Eigen::VectorXd q = from, rates = zero;
        for (Eigen::Index i = 0; i < r; ++i) {
          const double w = i < basis.num_modes ? std::sqrt(std::max(basis.mode_omega2[i], 0.0)) : omega;
          q[i] += jump[i] * (1.0 - std::cos(w * t));
          rates[i] = jump[i] * w * std::sin(w * t);
        }
        samples.push_back({&remainder, 0.0, q, rates});
      }
    };
    step_responses(zero, sag, relaxed);
    if (centres.size() > 1) step_responses(sag, centres[1], active);
  }

  // perturbations: a quarter of the sag's largest displacement, at the pace of the lowest mode swinging through the sag
  const double amplitude = 0.25 * std::max(largest_nodal(equilibrium), 1e-12);
  std::mt19937 generator(20080811);  // fixed: the same weights every run
  std::normal_distribution<double> normal;
  auto random_direction = [&]() {
    Eigen::VectorXd d(r);
    for (Eigen::Index i = 0; i < r; ++i) d[i] = normal(generator);
    const double size = largest_nodal(basis.vectors() * d);
    return size > 0.0 ? Eigen::VectorXd(d / size) : Eigen::VectorXd(zero);
  };
  constexpr int perturbations = 6;  // per centre and activation
  for (const Eigen::VectorXd& centre : centres)
    for (const solve::ElementRemainder* remainder : {&relaxed, &active})
      for (int k = 0; k < perturbations; ++k) {
        const Eigen::VectorXd q = centre + amplitude * random_direction();
        const Eigen::VectorXd rates = 4.0 * omega * amplitude * random_direction();
        samples.push_back({remainder, 0.0, q, rates});
      }
  return samples;
}

std::unique_ptr<MuscleCubature> build_muscle_cubature(const Model& model, const MuscleSystem& system,
                                                      const solve::ReducedBasis& basis,
                                                      const Eigen::VectorXd& equilibrium,
                                                      const std::optional<Eigen::VectorXd>& active_equilibrium,
                                                      double tolerance) {
  const auto start = std::chrono::steady_clock::now();
  const scene::ReductionSettings& settings = *model.reduction;
  auto out = std::make_unique<MuscleCubature>();
  try {
    out->elements = std::make_unique<MuscleElements>(system);
  } catch (const std::invalid_argument& e) {
    throw InputError(settings.file, settings.line, std::string("[reduction] cubature_tolerance: ") + e.what());
  }
  const MuscleSystem relaxed_system = model.system_with_activation(0.0);
  const MuscleSystem active_system = model.system_with_activation(1.0);
  const MuscleElements relaxed(relaxed_system), active(active_system);
  const std::vector<solve::CubatureSample> samples =
      cubature_samples(basis, equilibrium, active_equilibrium, relaxed, active);
  out->fit = solve::fit_cubature(*out->elements, basis.vectors(), samples, tolerance);
  out->cubature = std::make_unique<solve::ReducedCubature>(*out->elements, basis.vectors(), out->fit.rule);
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace myofem::model
