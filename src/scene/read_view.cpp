// The tables of the frames' look: [camera], [[light]] and [render].

#include <utility>

#include <Eigen/Geometry>

#include "scene/table_readers.hpp"

namespace myofem::scene {

CameraSpec read_camera(TableReader& table) {
  CameraSpec c;
  c.line = table.line_of("");
  for (auto [key, value] : {std::pair{"eye", &c.eye}, std::pair{"target", &c.target}, std::pair{"up", &c.up}})
    if (table.has(key)) *value = table.required_vector3(key);
  c.fov_deg = table.positive_number("fov_deg", c.fov_deg);
  if (c.fov_deg >= 170.0) table.fail("fov_deg", "must be below 170");
  if (c.up && c.up->norm() < 1e-12) table.fail("up", "must not be zero");
  if (c.eye && c.target && (*c.eye - *c.target).norm() < 1e-9) table.fail("eye", "must differ from target");
  if (c.eye && c.target && c.up && c.up->cross(*c.eye - *c.target).norm() < 1e-9 * c.up->norm())
    table.fail("up", "must not be parallel to the view direction");
  return c;
}

LightSpec read_light(TableReader& table) {
  LightSpec light;
  light.direction = table.vector3("direction", light.direction);
  if (light.direction.norm() < 1e-12) table.fail("direction", "must not be zero");
  light.color = table.vector3("color", light.color);
  if ((light.color.array() < 0.0).any()) table.fail("color", "must not be negative");
  light.intensity = table.number("intensity", light.intensity);
  if (light.intensity < 0.0) table.fail("intensity", "must be >= 0");
  light.shadow = table.boolean("shadow", light.shadow);
  return light;
}

RenderSpec read_render(TableReader& table) {
  RenderSpec r;
  r.fps = table.positive_number("fps", r.fps);
  const long width = table.integer("width", r.width), height = table.integer("height", r.height);
  if (width < 2 || width > 8192) table.fail("width", "must lie in 2..8192");
  if (height < 2 || height > 8192) table.fail("height", "must lie in 2..8192");
  r.width = static_cast<int>(width);
  r.height = static_cast<int>(height);
  const long msaa = table.integer("msaa", r.msaa);
  if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8) table.fail("msaa", "must be 1, 2, 4 or 8");
  r.msaa = static_cast<int>(msaa);
  r.arrows = table.boolean("arrows", r.arrows);
  if (table.has("arrow_length")) r.arrow_length = table.positive_number("arrow_length");
  r.arrow_scale = table.number("arrow_scale", r.arrow_scale);
  if (r.arrow_scale < 0.0) table.fail("arrow_scale", "must be >= 0");
  if (table.has("arrow_radius")) r.arrow_radius = table.positive_number("arrow_radius");
  r.arrow_color = table.color("arrow_color", r.arrow_color);
  r.wireframe = table.boolean("wireframe", r.wireframe);
  r.wireframe_color = table.color("wireframe_color", r.wireframe_color);
  if (table.has("mesh_surface")) r.mesh_surface = table.boolean("mesh_surface", false);
  r.mesh_color = table.color("mesh_color", r.mesh_color);
  r.background = table.color("background", r.background);
  r.ground = table.boolean("ground", r.ground);
  if (table.has("ground_height")) r.ground_height = table.required_number("ground_height");
  r.ground_color = table.color("ground_color", r.ground_color);
  return r;
}

}  // namespace myofem::scene
