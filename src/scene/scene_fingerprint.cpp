#include "scene/scene_fingerprint.hpp"

#include "util/fnv1a.hpp"

namespace myofem::scene {

namespace {

/// Bumped whenever the list of hashed values changes.
constexpr int fingerprint_layout = 3;  // 2: the [joint]; 3: the [[collider]]s

template <class Container>
void add_all(Fnv1a64& hash, const Container& values) {
  hash.add(values.size());
  for (const auto& v : values) hash.add(v);
}

void add_vector(Fnv1a64& hash, const Eigen::Vector3d& v) {
  for (int d = 0; d < 3; ++d) hash.add(v[d]);
}

void add_mesh(Fnv1a64& hash, const fem::Mesh& mesh) {
  hash.add(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int d = 0; d < 3; ++d) hash.add(mesh.nodes(n, d));
  hash.add(mesh.num_elements());
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int k = 0; k < fem::hex20::num_nodes; ++k) hash.add(mesh.elements(e, k));
}

void add_muscle(Fnv1a64& hash, const MuscleSpec& m) {
  hash.add(m.max_isometric_force);
  add_all(hash, m.elements);
  hash.add(m.fiber_direction);
  if (m.fiber_axis) add_vector(hash, *m.fiber_axis);  // (nothing without: older caches still match)
  hash.add(m.fiber_length);
  hash.add(static_cast<int>(m.force_split));
  hash.add(m.max_shortening_velocity);
  hash.add(m.pennation);
  hash.add(m.force_velocity);
  add_all(hash, m.activation_times);
  add_all(hash, m.activation_values);
  hash.add(m.activation_dynamics);
  hash.add(m.activation_time);
  hash.add(m.deactivation_time);
}

void add_tendon(Fnv1a64& hash, const TendonSpec& t) {
  add_all(hash, t.nodes);
  add_vector(hash, t.direction);
  hash.add(t.rest_length);
  hash.add(t.damping_ratio);
  hash.add(t.max_force);
  add_all(hash, t.motion_times);
  hash.add(t.motion_offsets.size());
  for (const auto& offset : t.motion_offsets) add_vector(hash, offset);
  hash.add(t.measure);
}

void add_joint(Fnv1a64& hash, const JointSpec& j) {
  hash.add(j.dynamic);
  add_vector(hash, j.hinge);
  add_vector(hash, j.axis);
  add_vector(hash, j.insertion);
  add_all(hash, j.nodes);
  hash.add(j.rest_angle);
  hash.add(j.initial_angle);
  hash.add(j.min_angle);
  hash.add(j.max_angle);
  hash.add(j.mass);
  add_vector(hash, j.hand);
  add_vector(hash, j.center_of_mass);
  hash.add(j.inertia);
  hash.add(j.hand_mass);
  hash.add(j.damping);
  hash.add(j.limit_stiffness);
  hash.add(j.tendon_rest_length);
  hash.add(j.tendon_max_force);
  hash.add(j.tendon_damping_ratio);
  add_vector(hash, j.applied_force);
}

void add_collider(Fnv1a64& hash, const ColliderSpec& c) {
  hash.add(c.geometry_fingerprint);
  hash.add(c.law.stiffness);
  hash.add(c.law.margin);
  hash.add(c.damping);
  add_all(hash, c.nodes);
  add_all(hash, c.surfaces);
}

void add_simulation(Fnv1a64& hash, const SimulationSettings& s) {
  hash.add(s.duration);
  hash.add(s.rtol);
  hash.add(s.atol);
  hash.add(s.max_step);
  hash.add(s.max_num_steps);
  hash.add(s.method);
  hash.add(s.linear_solver);
  hash.add(s.lumped_mass);
  // the solver's tuning changes the steps, so the trajectory (at the tolerance)
  hash.add(s.atol_velocity);
  hash.add(s.newton_matrix);
  hash.add(s.max_steps_between_setups);
  hash.add(s.max_steps_between_jacobians);
  hash.add(s.max_gamma_change);
  // added later: hashed only when set, so that the caches written before keep their fingerprints
  if (s.max_order != 0) {
    hash.add(std::string("max_order"));
    hash.add(s.max_order);
  }
  if (s.stability_limit_detection) hash.add(std::string("stability_limit_detection"));
}

}  // namespace

std::uint64_t trajectory_fingerprint(const Scene& scene) {
  Fnv1a64 hash;
  hash.add(fingerprint_layout);
  add_mesh(hash, scene.mesh);
  hash.add(scene.material_model);
  hash.add(scene.material.youngs_modulus);
  hash.add(scene.material.poisson_ratio);
  hash.add(scene.material.density);
  add_vector(hash, scene.gravity);
  add_all(hash, scene.fixed_dofs());
  hash.add(scene.nodal_loads.size());
  for (const auto& load : scene.nodal_loads) {
    add_all(hash, load.nodes);
    add_vector(hash, load.force);
  }
  hash.add(scene.damping.mass);
  hash.add(scene.damping.stiffness);
  hash.add(scene.muscle.has_value());
  if (scene.muscle) add_muscle(hash, *scene.muscle);
  hash.add(scene.tendons.size());
  for (const auto& tendon : scene.tendons) add_tendon(hash, tendon);
  hash.add(scene.joint.has_value());
  if (scene.joint) add_joint(hash, *scene.joint);
  hash.add(scene.colliders.size());
  for (const auto& collider : scene.colliders) add_collider(hash, collider);
  add_simulation(hash, scene.simulation);
  hash.add(scene.render.fps);
  return hash.value();
}

}  // namespace myofem::scene
