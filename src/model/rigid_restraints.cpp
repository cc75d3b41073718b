#include "model/rigid_restraints.hpp"

#include "fem/mesh_parts.hpp"
#include "util/errors.hpp"

namespace myofem::model {

namespace {

/// A node held in all three directions.
void hold_node(const fem::Mesh& mesh, const fem::MeshParts& parts, int node,
               std::vector<solve::PointRestraint>& restraints) {
  const Eigen::Vector3d point = mesh.nodes.row(node).transpose();
  for (int axis = 0; axis < 3; ++axis)
    restraints.push_back({parts.part_of_node[static_cast<std::size_t>(node)], point, Eigen::Vector3d::Unit(axis)});
}

/// How a collider holds the points that collide with it: along the
/// surface's normal (what frictionless contact does), or, to tell sliding
/// from the rest, in every direction.
enum class ContactHold { normal, every_direction };

void add_contact_restraints(const fem::Mesh& mesh, const fem::MeshParts& parts, const contact::Collider& collider,
                            ContactHold hold, std::vector<solve::PointRestraint>& restraints) {
  auto hold_along_normal = [&](int part, const Eigen::Vector3d& point) {
    if (hold == ContactHold::every_direction) {
      for (int axis = 0; axis < 3; ++axis) restraints.push_back({part, point, Eigen::Vector3d::Unit(axis)});
      return;
    }
    restraints.push_back({part, point, collider.distance->evaluate(point).normal});
  };
  for (int node : collider.nodes)
    hold_along_normal(parts.part_of_node[static_cast<std::size_t>(node)], mesh.nodes.row(node).transpose());
  for (const auto& surface : collider.surfaces) {
    const auto& weights = surface->interpolation;
    for (Eigen::Index vertex = 0; vertex < weights.outerSize(); ++vertex) {
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      int part = -1;
      for (contact::EmbeddedPoints::Weights::InnerIterator it(weights, vertex); it; ++it) {
        point += it.value() * mesh.nodes.row(it.col()).transpose();
        part = parts.part_of_node[static_cast<std::size_t>(it.col())];
      }
      if (part >= 0) hold_along_normal(part, point);
    }
  }
}

std::vector<solve::PointRestraint> restraints_of(const Model& model, const fem::MeshParts& parts, bool elastic_only,
                                                 ContactHold contact_hold = ContactHold::normal) {
  const fem::Mesh& mesh = model.body->mesh();
  const fem::DofMap& dofs = model.body->dofs();
  std::vector<solve::PointRestraint> restraints;
  for (int dof = 0; dof < dofs.num_full(); ++dof)
    if (dofs.is_fixed(dof))
      restraints.push_back({parts.part_of_node[static_cast<std::size_t>(dof / 3)],
                            mesh.nodes.row(dof / 3).transpose(), Eigen::Vector3d::Unit(dof % 3)});
  if (elastic_only) return restraints;
  for (const auto& group : model.tendons.groups())
    for (int i = 0; i < group.size(); ++i)
      if (group.max_forces[static_cast<std::size_t>(i)] > 0.0) hold_node(mesh, parts, group.nodes[static_cast<std::size_t>(i)], restraints);
  if (model.joint && model.joint->dynamic) {
    const auto& tendons = model.joint->tendons;
    for (std::size_t i = 0; i < tendons.nodes.size(); ++i)
      if (tendons.max_forces[i] > 0.0) hold_node(mesh, parts, tendons.nodes[i], restraints);
  }
  if (model.contact)
    for (const auto& collider : model.contact->colliders()) add_contact_restraints(mesh, parts, collider, contact_hold, restraints);
  return restraints;
}

}  // namespace

std::vector<solve::FreeRigidMotions> free_rigid_motions(const Model& model, bool elastic_only,
                                                        const std::vector<int>& held_nodes) {
  const fem::Mesh& mesh = model.body->mesh();
  const fem::MeshParts parts = fem::mesh_parts(mesh);
  std::vector<solve::PointRestraint> restraints = restraints_of(model, parts, elastic_only);
  for (int node : held_nodes) hold_node(mesh, parts, node, restraints);
  return solve::unresisted_rigid_motions(mesh.nodes, parts.part_of_node, parts.num_parts(), restraints);
}

std::vector<int> dofs_holding_free_motions(const Model& model) {
  const auto free = free_rigid_motions(model);
  if (free.empty()) return {};
  const fem::Mesh& mesh = model.body->mesh();
  const fem::MeshParts parts = fem::mesh_parts(mesh);
  return solve::dofs_holding(free, mesh.nodes, parts.part_of_node, model.body->dofs().free_to_full());
}

Eigen::VectorXd without_free_motions(const Model& model, const Eigen::VectorXd& displacement) {
  const auto free = free_rigid_motions(model);
  if (free.empty()) return displacement;
  const fem::Mesh& mesh = model.body->mesh();
  const fem::MeshParts parts = fem::mesh_parts(mesh);
  return solve::without_free_motions(free, mesh.nodes, parts.part_of_node, model.body->dofs().free_to_full(),
                                     displacement);
}

std::string free_motions_phrase(const Model& model, const std::vector<solve::FreeRigidMotions>& free) {
  if (free.empty()) return "";
  const fem::Mesh& mesh = model.body->mesh();
  const fem::MeshParts parts = fem::mesh_parts(mesh);
  std::string text;
  for (const auto& motions : free) {
    text += text.empty() ? "nothing holds " : "; nothing holds ";
    text += parts.num_parts() > 1 ? "the part of the mesh with element " +
                                        std::to_string(mesh.element_ids[static_cast<std::size_t>(
                                            parts.first_element[static_cast<std::size_t>(motions.part)])])
                                  : std::string("the body");
    text += " against " + solve::describe_rigid_motions(motions);
  }
  return text;
}

void require_held(const scene::Scene& scene, const Model& model) {
  const auto free = free_rigid_motions(model);
  if (free.empty()) return;
  const fem::Mesh& mesh = model.body->mesh();
  const fem::MeshParts parts = fem::mesh_parts(mesh);
  std::string hint = ": add [[fixed]] nodes, tendons or a collider";
  if (model.contact) {
    // only sliding on frictionless contact left free: a body resting on a
    // floor is held as long as the loads do not push it along (its
    // equilibrium is then the one that does not slide)
    const bool only_sliding = solve::unresisted_rigid_motions(mesh.nodes, parts.part_of_node, parts.num_parts(),
                                                              restraints_of(model, parts, false,
                                                                            ContactHold::every_direction))
                                  .empty();
    const Eigen::VectorXd loads = model.body->dofs().expand(model.operators->external_force);
    bool pushed = false;
    for (const auto& motions : free)
      pushed = pushed || solve::push_along_free_motions(motions, mesh.nodes, parts.part_of_node, loads) > 1e-9;
    if (only_sliding && !pushed) return;
    hint = only_sliding ? " (contact is frictionless: a collider holds only along its surface's normal), and the"
                          " loads push it along: add [[fixed]] nodes or tendons"
                        : hint + " (contact is frictionless: a collider holds only along its surface's normal)";
  }
  throw InputError(scene.file, 0, free_motions_phrase(model, free) + hint);
}

}  // namespace myofem::model
