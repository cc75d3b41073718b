#include "model/model.hpp"

#include <algorithm>
#include <map>

#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/boundary_faces.hpp"
#include "model/basis_key.hpp"
#include "model/model_memory.hpp"
#include "scene/muscle_scene.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

namespace {

muscle::TendonGroup make_tendon_group(const scene::Scene& scene, const scene::TendonSpec& spec, const fem::ElasticBody* body) {
  muscle::TendonGroup group;
  group.name = spec.name;
  group.nodes = spec.nodes;
  group.damping_ratio = spec.damping_ratio;
  const double per_tendon = spec.max_force / static_cast<double>(spec.nodes.size());
  for (int node : spec.nodes) {
    const Eigen::Vector3d rest = scene.mesh.nodes.row(node).transpose();
    group.anchors.push_back(rest + (spec.rest_length - spec.slack) * spec.direction);
    group.rest_lengths.push_back(spec.rest_length);
    group.max_forces.push_back(per_tendon);
  }
  // a tendon's damping is scaled by its node's mass (HRZ-lumped: positive)
  if (body) group.node_masses = body->lumped_node_masses(spec.nodes);
  std::vector<double> dx, dy, dz;
  for (const auto& offset : spec.motion_offsets) {
    dx.push_back(offset.x());
    dy.push_back(offset.y());
    dz.push_back(offset.z());
  }
  group.motion = {muscle::PiecewiseLinear(spec.motion_times, dx), muscle::PiecewiseLinear(spec.motion_times, dy),
                  muscle::PiecewiseLinear(spec.motion_times, dz)};
  return group;
}

std::optional<fem::NonlinearModel> nonlinear_model(scene::MaterialModel model) {
  switch (model) {
    case scene::MaterialModel::linear: return std::nullopt;
    case scene::MaterialModel::corotational: return fem::NonlinearModel::corotational;
    case scene::MaterialModel::neo_hookean: return fem::NonlinearModel::neo_hookean;
  }
  return std::nullopt;
}

muscle::ForceSplit force_split(scene::FiberForceSplit split) {
  switch (split) {
    case scene::FiberForceSplit::series: return muscle::ForceSplit::series;
    case scene::FiberForceSplit::cross_section: return muscle::ForceSplit::cross_section;
    case scene::FiberForceSplit::paper: return muscle::ForceSplit::paper;
  }
  return muscle::ForceSplit::series;
}

JointModel make_joint(const scene::Scene& scene, const scene::JointSpec& spec, const fem::ElasticBody* elastic) {
  JointModel joint;
  joint.name = spec.name;
  joint.dynamic = spec.coupling == scene::Coupling::dynamic;
  joint.nodes = spec.nodes;
  joint.initial_angle = spec.initial_angle;
  joint.gravity = scene.gravity;
  rigid::HingedBody& body = joint.body;
  body.joint = rigid::HingeJoint{spec.hinge, spec.axis, spec.rest_angle, spec.min_angle, spec.max_angle};
  body.mass = spec.mass;
  body.center_of_mass = spec.center_of_mass;
  body.hand = spec.hand;
  body.hand_mass = spec.hand_mass;
  body.insertion = spec.insertion;
  body.applied_force = spec.applied_force;
  body.damping = spec.damping;
  body.limit_stiffness = spec.limit_stiffness;
  body.inertia = spec.inertia > 0.0 ? spec.inertia : body.rod_inertia();
  if (joint.dynamic && spec.tendon_max_force > 0.0) {
    const double per_tendon = spec.tendon_max_force / static_cast<double>(std::max<std::size_t>(1, spec.nodes.size()));
    for (int node : spec.nodes) {
      const double distance = (scene.mesh.nodes.row(node).transpose() - spec.insertion).norm();
      joint.tendons.nodes.push_back(node);
      joint.tendons.rest_lengths.push_back(spec.tendon_rest_length > 0.0 ? spec.tendon_rest_length : distance);
      joint.tendons.max_forces.push_back(per_tendon);
    }
    joint.tendons.damping_ratio = spec.tendon_damping_ratio;
    if (elastic) joint.tendons.node_masses = elastic->lumped_node_masses(joint.tendons.nodes);
  }
  return joint;
}

/// The contact set of the scene's colliders; each surface a collider names is
/// loaded and embedded once, shared by every collider that names it.
std::shared_ptr<const contact::ContactSet> make_contact(const scene::Scene& scene) {
  if (scene.colliders.empty()) return nullptr;
  std::map<int, std::shared_ptr<const contact::EmbeddedPoints>> embedded;
  std::vector<contact::Collider> colliders;
  for (const auto& spec : scene.colliders) {
    contact::Collider collider;
    collider.name = spec.name;
    collider.distance = spec.distance;
    collider.law = spec.law;
    collider.damping = spec.damping;
    collider.nodes = spec.nodes;
    for (int index : spec.surfaces) {
      auto& points = embedded[index];
      if (!points) {
        const scene::SurfaceSpec& surface = scene.surfaces[index];
        try {
          const auto mesh = embed::load_surface(surface.file, surface.scale);
          points = std::make_shared<const contact::EmbeddedPoints>(contact::EmbeddedPoints::from_interpolation(
              surface.name,
              embed::SurfaceEmbedding::embed(scene.mesh, mesh, surface.tolerance, surface.file).interpolation()));
        } catch (const InputError& e) {
          throw InputError(scene.file, surface.line, e.reason());
        }
      }
      collider.surfaces.push_back(points);
    }
    colliders.push_back(std::move(collider));
  }
  return std::make_shared<const contact::ContactSet>(std::move(colliders));
}

/// A [joint] that several muscles' [[joint.tendons]] drive; `muscles` their
/// models, whose bodies give the tendons' node masses (their damping's scale)
/// where `moving`.
JointModel make_shared_joint(const scene::Scene& scene, const scene::JointSpec& spec, const std::vector<Model>& muscles,
                             bool moving) {
  scene::JointSpec body_only = spec;
  body_only.tendon_max_force = 0.0;  // the insertions below take the tendons
  JointModel joint = make_joint(scene, body_only, nullptr);  // no tendons of its own: no masses needed
  if (!joint.dynamic) return joint;
  for (const scene::JointTendonSpec& t : spec.tendons) {
    MuscleInsertion insertion;
    insertion.muscle = t.muscle;
    insertion.insertion = t.insertion;
    const int first = scene.muscles[t.muscle].first_node;
    const double per_tendon = t.max_force / static_cast<double>(t.nodes.size());
    for (int node : t.nodes) {
      const double distance = (scene.mesh.nodes.row(node).transpose() - t.insertion).norm();
      insertion.nodes.push_back(node - first);
      insertion.rest_lengths.push_back(t.rest_length > 0.0 ? t.rest_length : distance);
      insertion.max_forces.push_back(per_tendon);
    }
    insertion.damping_ratio = t.damping_ratio;
    if (moving) insertion.node_masses = muscles[static_cast<std::size_t>(t.muscle)].body->lumped_node_masses(insertion.nodes);
    joint.insertions.push_back(std::move(insertion));
  }
  return joint;
}

/// The contact between the muscles: each one's boundary and, where asked,
/// its embedded surfaces' vertices (loaded and embedded in its own mesh).
std::shared_ptr<const contact::MuscleContact> make_muscle_contact(const scene::Scene& scene) {
  const scene::MuscleContactSpec& spec = *scene.muscle_contact;
  std::vector<contact::ContactBody> bodies;
  for (std::size_t i = 0; i < scene.muscles.size(); ++i) {
    const scene::MuscleEntry& entry = scene.muscles[i];
    contact::ContactBody body;
    body.name = entry.name;
    body.first_node = entry.first_node;
    body.rest_positions = Eigen::Map<const Eigen::VectorXd>(entry.mesh.nodes.data(), entry.mesh.num_dofs());
    body.faces = fem::boundary_faces(entry.mesh);
    if (spec.surfaces)
      for (const scene::SurfaceSpec& surface : scene.surfaces) {
        if (!surface.embedded || surface.muscle != static_cast<int>(i)) continue;
        try {
          const auto mesh = embed::load_surface(surface.file, surface.scale);
          body.surfaces.push_back(std::make_shared<const contact::EmbeddedPoints>(contact::EmbeddedPoints::from_interpolation(
              surface.name.empty() ? surface.file : surface.name,
              embed::SurfaceEmbedding::embed(entry.mesh, mesh, surface.tolerance, surface.file).interpolation())));
        } catch (const InputError& e) {
          throw InputError(scene.file, surface.line, e.reason());
        }
      }
    bodies.push_back(std::move(body));
  }
  try {
    return std::make_shared<const contact::MuscleContact>(std::move(bodies), spec.law, spec.damping, spec.blend);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.file, spec.line, std::string("[muscle_contact]: ") + e.what());
  }
}

/// The constant loads one by one, for the reduced basis (Model::load_cases).
std::vector<Model::LoadCase> reduction_load_cases(const scene::Scene& scene, const fem::ElasticBody& body) {
  std::vector<Model::LoadCase> cases;
  if (scene.gravity.squaredNorm() > 0.0) cases.push_back({"gravity", body.body_force(scene.gravity)});
  for (const auto& load : scene.nodal_loads) {
    Eigen::VectorXd full = Eigen::VectorXd::Zero(body.dofs().num_full());
    for (int node : load.nodes) full.segment<3>(3 * node) = load.force;
    cases.push_back({"[[nodal_load]] '" + load.nset + "'", body.dofs().restrict(full)});
  }
  return cases;
}

/// A scene of [[muscles]]: each muscle's model from its own scene, then what couples them.
Model build_muscles_model(const scene::Scene& scene, double end_time, ModelParts parts) {
  Model model;
  for (std::size_t i = 0; i < scene.muscles.size(); ++i) {
    const scene::Scene own = scene::muscle_scene(scene, static_cast<int>(i));
    model.muscles.push_back(build_model(own, end_time, parts));
    // [reduction] is the scene's; each muscle's constant loads join its basis
    if (scene.reduction && parts == ModelParts::full)
      model.muscles.back().load_cases = reduction_load_cases(own, *model.muscles.back().body);
    model.muscle_names.push_back(scene.muscles[i].name);
    model.muscle_first_nodes.push_back(scene.muscles[i].first_node);
  }
  if (scene.joint) {
    model.joint = make_shared_joint(scene, *scene.joint, model.muscles, parts == ModelParts::full);
    model.joint_spec = scene.joint;
  }
  if (scene.reduction) {
    model.reduction = scene.reduction;
    model.reduction->cutoff_hz = scene.reduction->cutoff(scene.render.fps);
  }
  if (scene.muscle_contact && parts == ModelParts::full) {
    MYOFEM_PROFILE_SCOPE("scene.muscle_contact");
    model.muscle_contact = make_muscle_contact(scene);
  }
  return model;
}

}  // namespace

Model build_model(const scene::Scene& scene, double end_time, ModelParts parts) {
  MYOFEM_PROFILE_SCOPE("scene.build_model");
  // refused before anything large is allocated
  if (parts == ModelParts::full) require_memory(scene);
  if (scene.has_muscles()) return build_muscles_model(scene, end_time, parts);
  Model model;
  model.body = std::make_unique<fem::ElasticBody>(scene.mesh, scene.material, scene.fixed_dofs());
  if (parts == ModelParts::full) {
    // new from the prvalue, not make_unique: that would move, and moving
    // Eigen 3.4's SparseMatrix copies it
    model.operators.reset(new ElasticOperators(make_elastic_operators(
        *model.body, scene.gravity, scene.nodal_force(), scene.damping.mass, scene.damping.stiffness,
        scene.simulation.mass_matrix == scene::MassMatrix::lumped, nonlinear_model(scene.material_model))));
  }

  if (scene.muscle) {
    const scene::MuscleSpec& m = *scene.muscle;
    model.max_isometric_force = m.max_isometric_force;
    const std::vector<int> directions = m.fiber_axis
                                            ? muscle::natural_directions_along(scene.mesh, m.elements, *m.fiber_axis)
                                            : std::vector<int>(m.elements.size(), static_cast<int>(m.fiber_direction));
    const muscle::ForceSplit split = force_split(m.fiber_force_split);
    auto fibers = muscle::make_edge_fibers(scene.mesh, m.elements, directions, m.max_isometric_force, split,
                                           m.fiber_length);
    muscle::FiberProperties properties;
    properties.max_shortening_velocity = m.max_shortening_velocity;
    properties.pennation = m.pennation;
    properties.force_velocity = m.force_velocity;
    properties.applied_fraction = split == muscle::ForceSplit::paper ? 0.5 : 1.0;
    model.fibers.emplace(std::move(fibers), properties);
    muscle::PiecewiseLinear schedule(m.activation_times, m.activation_values);
    if (m.activation_dynamics)
      model.activation.emplace(schedule, muscle::ActivationDynamics{m.activation_time, m.deactivation_time}, end_time);
    else
      model.activation.emplace(schedule);
  }

  // the tendons' node masses (their damping's scale) only where they move
  const fem::ElasticBody* moving = parts == ModelParts::full ? model.body.get() : nullptr;
  std::vector<muscle::TendonGroup> groups;
  for (const auto& spec : scene.tendons) groups.push_back(make_tendon_group(scene, spec, moving));
  model.tendons = muscle::TendonSet(std::move(groups));
  model.measured_tendon = scene.measured_tendon;
  if (scene.joint) {
    model.joint = make_joint(scene, *scene.joint, moving);
    model.joint_spec = scene.joint;
  }
  {
    MYOFEM_PROFILE_SCOPE("scene.contact");
    model.contact = make_contact(scene);
  }
  if (scene.reduction) {
    model.reduction = scene.reduction;
    model.reduction->cutoff_hz = scene.reduction->cutoff(scene.render.fps);
    if (!scene.reduction->basis_cache.empty() && parts == ModelParts::full)
      model.basis_cache = Model::BasisCacheFile{scene.reduction->basis_cache, basis_key(scene)};
    if (parts == ModelParts::full) model.load_cases = reduction_load_cases(scene, *model.body);
  }
  return model;
}

MuscleSystem Model::system() const {
  MuscleSystem system(*body, *operators, fibers, tendons,
                             activation ? *activation : muscle::Activation(muscle::PiecewiseLinear::constant(0.0)));
  system.set_contact(contact);
  return system;
}

JointedMuscleSystem Model::jointed(MuscleSystem muscle) const {
  return JointedMuscleSystem(std::move(muscle), joint->body, joint->tendons, joint->gravity, joint->initial_angle);
}

MuscleSystem Model::system_with_activation(double value) const {
  MuscleSystem system(*body, *operators, fibers, tendons,
                             muscle::Activation(muscle::PiecewiseLinear::constant(value)));
  system.set_contact(contact);
  return system;
}

namespace {

std::optional<SharedJoint> shared_joint(const Model& model, double fraction) {
  if (!model.joint || !model.joint->dynamic) return std::nullopt;
  SharedJoint joint;
  joint.body = model.joint->body;
  joint.insertions = model.joint->insertions;
  joint.gravity = fraction * model.joint->gravity;  // the hand load's too
  joint.body.applied_force *= fraction;
  joint.initial_angle = model.joint->initial_angle;
  return joint;
}

}  // namespace

MultiMuscleSystem Model::muscles_system() const {
  std::vector<MuscleSystem> systems;
  for (const Model& m : muscles) systems.push_back(m.system());
  return MultiMuscleSystem(std::move(systems), muscle_contact, shared_joint(*this, 1.0));
}

MultiMuscleSystem Model::muscles_system_with_activation(double activation) const {
  std::vector<MuscleSystem> systems;
  for (const Model& m : muscles) systems.push_back(m.system_with_activation(activation));
  return MultiMuscleSystem(std::move(systems), muscle_contact, shared_joint(*this, 1.0));
}

MultiMuscleSystem Model::muscles_system_at_rest(double fraction, std::vector<ElasticOperators>& scaled,
                                                std::optional<double> activation_override) const {
  scaled.clear();
  scaled.reserve(muscles.size());  // the systems refer to them: no reallocation
  std::vector<MuscleSystem> systems;
  for (const Model& m : muscles) {
    scaled.push_back(*m.operators);
    scaled.back().external_force *= fraction;
    const double activation = !m.fibers ? 0.0
                              : activation_override ? *activation_override
                              : m.activation ? (*m.activation)(0.0)
                                             : 0.0;
    MuscleSystem system(*m.body, scaled.back(), m.fibers, m.tendons,
                        muscle::Activation(muscle::PiecewiseLinear::constant(fraction * activation)));
    system.set_contact(m.contact);
    systems.push_back(std::move(system));
  }
  return MultiMuscleSystem(std::move(systems), muscle_contact, shared_joint(*this, fraction));
}

}  // namespace myofem::model
