#include "model/correction_loads.hpp"

#include <algorithm>

namespace myofem::model {

namespace {

void add(CorrectionLoads& out, const Eigen::VectorXd& load, const std::string& name) {
  if (!(load.squaredNorm() > 0.0)) return;
  out.loads.conservativeResize(load.size(), out.loads.cols() + 1);
  out.loads.col(out.loads.cols() - 1) = load;
  out.names.push_back(name);
}

}  // namespace

CorrectionLoads correction_loads(const Model& model, const Eigen::VectorXd& displacement) {
  const fem::ElasticBody& body = *model.body;
  const fem::DofMap& dofs = body.dofs();
  const auto& nodes = body.mesh().nodes;
  const Eigen::VectorXd x =
      Eigen::Map<const Eigen::VectorXd>(nodes.data(), nodes.size()) + dofs.expand(displacement);
  CorrectionLoads out;
  out.loads.resize(dofs.num_free(), 0);

  for (const auto& load : model.load_cases) add(out, load.force, load.name);

  if (model.fibers) {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(x.size());
    model.fibers->add_forces(x, Eigen::VectorXd::Zero(x.size()), 1.0, full);
    add(out, dofs.restrict(full), "fibers at full activation");
  }

  for (const auto& group : model.tendons.groups()) {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(x.size());
    for (int i = 0; i < group.size(); ++i) {
      const int node = group.nodes[static_cast<std::size_t>(i)];
      const Eigen::Vector3d toward = group.anchor(i, 0.0) - x.segment<3>(3 * node);
      if (toward.norm() > 0.0) full.segment<3>(3 * node) += toward.normalized();
    }
    add(out, dofs.restrict(full), "tendon group '" + group.name + "'");
  }

  if (model.contact) {
    for (const auto& collider : model.contact->colliders()) {
      // the nodes within a margin or two of the closest one: those that touch or will
      std::vector<std::pair<double, int>> near;
      double closest = 1e300;
      for (int node : collider.nodes) {
        const double d = collider.distance->evaluate(x.segment<3>(3 * node)).distance;
        closest = std::min(closest, d);
        near.emplace_back(d, node);
      }
      Eigen::VectorXd full = Eigen::VectorXd::Zero(x.size());
      const double band = closest + 2.0 * collider.law.margin;
      for (const auto& [d, node] : near)
        if (d <= band) full.segment<3>(3 * node) += collider.distance->evaluate(x.segment<3>(3 * node)).normal;
      add(out, dofs.restrict(full), "collider '" + collider.name + "'");
    }
  }
  return out;
}

}  // namespace myofem::model
