#include "io/model_summary_json.hpp"

#include <cmath>

namespace myofem::io {

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

JsonValue vector_json(const Eigen::Vector3d& v) {
  return std::move(JsonValue::array().push(v.x()).push(v.y()).push(v.z()));
}

JsonValue joint_json(const model::JointModel& joint) {
  const auto& body = joint.body;
  JsonValue out = JsonValue::object();
  out.add("name", joint.name)
      .add("coupling", joint.dynamic ? "dynamic" : "kinematic")
      .add("hinge", vector_json(body.joint.hinge))
      .add("axis", vector_json(body.joint.axis))
      .add("insertion", vector_json(body.insertion))
      .add("rest_angle_deg", degrees(body.joint.rest_angle))
      .add("limits_deg", std::move(JsonValue::array().push(degrees(body.joint.min_angle)).push(degrees(body.joint.max_angle))))
      .add("end_nodes", joint.nodes.size());
  if (joint.dynamic)
    out.add("mass_g", body.mass)
        .add("hand_mass_g", body.hand_mass)
        .add("inertia_g_cm2", body.inertia)
        .add("initial_angle_deg", degrees(joint.initial_angle))
        .add("insertion_tendons", joint.tendons.nodes.size());
  return out;
}

JsonValue collider_json(const model::ColliderSummary& c) {
  JsonValue out = JsonValue::object();
  out.add("name", c.name).add("shape", c.shape);
  if (c.num_triangles > 0) out.add("triangles", c.num_triangles);
  JsonValue surfaces = JsonValue::array();
  for (const std::string& name : c.surfaces) surfaces.push(name);
  out.add("stiffness", c.stiffness)
      .add("margin_cm", c.margin)
      .add("damping", c.damping)
      .add("nodes", c.num_nodes)
      .add("surfaces", std::move(surfaces));
  return out;
}

}  // namespace

JsonValue model_summary_json(const model::ModelSummary& s) {
  JsonValue colliders = JsonValue::array(JsonValue::Layout::one_member_per_line);
  for (const auto& c : s.colliders) colliders.push(collider_json(c));
  JsonValue out = JsonValue::object(JsonValue::Layout::one_member_per_line);
  out.add("scene", s.scene_file)
      .add("nodes", s.num_nodes)
      .add("unused_nodes", s.num_unused_nodes)
      .add("elements", s.num_elements)
      .add("dofs", s.num_dofs)
      .add("free_dofs", s.num_free_dofs)
      .add("fibers", s.num_fibers)
      .add("tendons", s.num_tendons)
      .add("surfaces", s.num_surfaces)
      .add("colliders", std::move(colliders))
      .add("material", s.material)
      .add("mass_g", s.mass)
      .add("frames", s.num_frames)
      .add("fps", s.fps);
  if (s.joint) out.add("joint", joint_json(*s.joint));
  return out;
}

}  // namespace myofem::io
