#include "model/muscle_elements.hpp"

namespace myofem::model {

namespace {

std::vector<int> node_dofs(const fem::DofMap& dofs, const std::vector<int>& nodes) {
  std::vector<int> out;
  for (int node : nodes)
    for (int c = 0; c < 3; ++c) out.push_back(dofs.free_index(3 * node + c));
  return out;
}

}  // namespace

MuscleElements::MuscleElements(const MuscleSystem& system) : m_system(system) {
  if (system.contact() && !system.contact()->empty())
    throw std::invalid_argument("cubature: contact with colliders is not a sum over elements");
  const fem::DofMap& dofs = system.body().dofs();
  if (system.fibers())
    for (int i = 0; i < system.fibers()->num_fibers(); ++i) {
      const muscle::Fiber& f = system.fibers()->fibers()[static_cast<std::size_t>(i)];
      const std::vector<int> nodes{f.node_a, f.node_b};
      m_elements.push_back({Kind::fiber, i, 0, nodes, node_dofs(dofs, nodes)});
      ++m_num_fibers;
    }
  if (system.operators().nonlinear) {
    const fem::Mesh& mesh = system.body().mesh();
    for (int e = 0; e < mesh.num_elements(); ++e) {
      std::vector<int> nodes;
      for (int a = 0; a < fem::hex20::num_nodes; ++a) nodes.push_back(mesh.elements(e, a));
      m_elements.push_back({Kind::brick, e, 0, nodes, node_dofs(dofs, nodes)});
      ++m_num_bricks;
    }
  }
  const auto& groups = system.tendons().groups();
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int i = 0; i < groups[g].size(); ++i) {
      const std::vector<int> nodes{groups[g].nodes[static_cast<std::size_t>(i)]};
      m_elements.push_back({Kind::tendon, i, static_cast<int>(g), nodes, node_dofs(dofs, nodes)});
      ++m_num_tendons;
    }
}

Eigen::Vector3d MuscleElements::position(const Element& element, int a, const Eigen::VectorXd& displacement) const {
  return m_system.body().mesh().nodes.row(element.nodes[static_cast<std::size_t>(a)]).transpose() +
         displacement.segment<3>(3 * a);
}

void MuscleElements::element_force(int e, double time, const Eigen::VectorXd& displacement,
                                   const Eigen::VectorXd& velocity, Eigen::VectorXd& force) const {
  const Element& element = m_elements[static_cast<std::size_t>(e)];
  force.resize(static_cast<Eigen::Index>(element.dofs.size()));
  switch (element.kind) {
    case Kind::fiber: {
      const Eigen::Vector3d pull =
          m_system.fibers()->pull(element.index, position(element, 0, displacement), position(element, 1, displacement),
                                  velocity.segment<3>(0), velocity.segment<3>(3), m_system.activation()(time),
                                  m_system.operators().stiffness_damping);
      force << pull, -pull;
      return;
    }
    case Kind::tendon:
      force = m_system.tendons().node_pull(element.group, element.index, position(element, 0, displacement),
                                           velocity.segment<3>(0), time);
      return;
    case Kind::brick: {
      const fem::hex20::NodeCoords u = Eigen::Map<const fem::hex20::NodeCoords>(displacement.data());
      fem::hex20::ElementVector internal;
      m_system.operators().nonlinear->element_force_and_tangent(element.index, u, internal, nullptr);
      force = -internal;
      return;
    }
  }
}

void MuscleElements::element_tangents(int e, double time, const Eigen::VectorXd& displacement,
                                      const Eigen::VectorXd& velocity, Eigen::MatrixXd& stiffness,
                                      Eigen::MatrixXd& damping) const {
  const Element& element = m_elements[static_cast<std::size_t>(e)];
  const Eigen::Index m = static_cast<Eigen::Index>(element.dofs.size());
  switch (element.kind) {
    case Kind::fiber: {
      Eigen::Matrix3d g, c;
      m_system.fibers()->pair_tangents(element.index, position(element, 0, displacement),
                                       position(element, 1, displacement), velocity.segment<3>(0),
                                       velocity.segment<3>(3), m_system.activation()(time),
                                       m_system.operators().stiffness_damping, g, c);
      stiffness.resize(6, 6);
      stiffness << g, -g, -g, g;
      damping.resize(6, 6);
      damping << c, -c, -c, c;
      return;
    }
    case Kind::tendon: {
      Eigen::Matrix3d k, c;
      m_system.tendons().node_tangents(element.group, element.index, position(element, 0, displacement),
                                       velocity.segment<3>(0), time, k, c);
      stiffness = k;
      damping = c;
      return;
    }
    case Kind::brick: {
      const fem::hex20::NodeCoords u = Eigen::Map<const fem::hex20::NodeCoords>(displacement.data());
      fem::hex20::ElementVector internal;
      fem::hex20::ElementMatrix tangent;
      m_system.operators().nonlinear->element_force_and_tangent(element.index, u, internal, &tangent);
      stiffness = tangent;  // -d(-f_int)/du
      damping.setZero(m, m);
      return;
    }
  }
}

}  // namespace myofem::model
