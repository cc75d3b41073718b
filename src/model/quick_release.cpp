#include "model/quick_release.hpp"

#include "model/muscle_trajectory.hpp"
#include "model/tension_length.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::model {

namespace {

Eigen::Vector3d centroid(const Eigen::VectorXd& x, const std::vector<int>& nodes) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int n : nodes) sum += x.segment<3>(3 * n);
  return sum / static_cast<double>(nodes.size());
}

}  // namespace

std::vector<QuickReleaseSample> run_quick_release(const MuscleSystem& system, int clamp_group,
                                                  const QuickReleaseProtocol& protocol,
                                                  const solve::IntegratorOptions& options, solve::IntegratorStats* stats) {
  const MuscleAxis axis = muscle_axis(system, clamp_group);

  // the stop: the clamp pays out `shortening` of slack at release, as a
  // released lever runs free until its stop; its anchors stay where they are
  // (anchors jumping toward the bone overtook the muscle's end, and its
  // tendons then pulled it from the far side)
  muscle::TendonSet tendons = system.tendons();
  tendons.groups()[clamp_group].payout = {protocol.release_time, protocol.release_duration, protocol.shortening};
  const MuscleSystem released(system.body(), system.operators(), system.fibers(), tendons, system.activation());

  // the muscle's length: between the attachment nodes of the clamp and of the others
  std::vector<int> clamp_nodes, other_nodes;
  for (std::size_t g = 0; g < tendons.groups().size(); ++g)
    for (int n : tendons.groups()[g].nodes) (static_cast<int>(g) == clamp_group ? clamp_nodes : other_nodes).push_back(n);

  std::vector<QuickReleaseSample> samples;
  const solve::IntegratorStats counters = integrate_trajectory(
      released, options, protocol.duration, protocol.output_interval,
      [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
        const Eigen::VectorXd x = released.positions(u);
        const double length = (centroid(x, clamp_nodes) - centroid(x, other_nodes)).dot(axis.direction);
        samples.push_back({t, released.muscle_force(clamp_group, t, u, v), length / axis.rest_length});
      });
  if (stats) *stats = counters;
  solve::record_in_profile(counters);
  return samples;
}

QuickReleaseProtocol quick_release_protocol(const scene::Scene& scene) {
  const scene::QuickReleaseSpec spec = scene.quick_release.value_or(scene::QuickReleaseSpec{});
  QuickReleaseProtocol protocol;
  protocol.release_time = spec.release_time;
  protocol.shortening = spec.shortening;
  protocol.release_duration = spec.release_duration;
  protocol.duration = scene.simulation.duration;
  protocol.output_interval = scene.simulation.output_interval;
  return protocol;
}

MuscleSystem without_force_velocity(const Model& model) {
  muscle::FiberProperties properties = model.fibers->properties();
  properties.force_velocity = false;
  return MuscleSystem(*model.body, *model.operators, muscle::FiberBundle(model.fibers->fibers(), properties),
                      model.tendons, *model.activation);
}

}  // namespace myofem::model
