#include "scene/movie_keys.hpp"

#include <cmath>

namespace myofem::scene {

CameraMotion read_camera_motion(TableReader& camera) {
  CameraMotion motion;
  motion.orbit_deg_per_s = camera.number("orbit_deg_per_s", motion.orbit_deg_per_s);
  motion.follow = camera.boolean("follow", motion.follow);
  motion.follow_time_constant = camera.number("follow_time_constant", motion.follow_time_constant);
  if (motion.follow_time_constant < 0.0) camera.fail("follow_time_constant", "must be >= 0 (s)");
  return motion;
}

std::vector<CameraKey> read_camera_keys(TableReader& top, const std::string& file) {
  std::vector<CameraKey> keys;
  for (const auto* item : top.table_array("camera_key")) {
    TableReader table(*item, file, "[[camera_key]]");
    CameraKey key;
    key.line = table.line_of("");
    key.time = table.required_number("time");
    if (key.time < 0.0) table.fail("time", "must be >= 0 (s)");
    if (!keys.empty() && !(key.time > keys.back().time))
      table.fail("time", "must be later than the key before (keys in time order)");
    for (auto [name, value] : {std::pair{"eye", &key.eye}, std::pair{"target", &key.target}, std::pair{"up", &key.up}})
      if (table.has(name)) *value = table.required_vector3(name);
    if (key.up && key.up->norm() < 1e-12) table.fail("up", "must not be zero");
    if (key.eye && key.target && (*key.eye - *key.target).norm() < 1e-9) table.fail("eye", "must differ from target");
    if (table.has("fov_deg")) {
      key.fov_deg = table.positive_number("fov_deg");
      if (*key.fov_deg >= 170.0) table.fail("fov_deg", "must be below 170");
    }
    table.finish();
    keys.push_back(key);
  }
  return keys;
}

FieldSpec read_field(TableReader& render) {
  FieldSpec spec;
  spec.line = render.line_of("color_by");
  const std::string name = render.string("color_by", "none");
  const auto fields = choices_of(ColorBy{});
  const std::optional<ColorBy> field = fields.parse(name);
  if (!field) render.fail("color_by", "unknown field '" + name + "' (known: " + fields.listing() + ")");
  spec.field = *field;
  if (render.has("color_map")) {
    const std::string map = render.required_string("color_map");
    const auto maps = choices_of(ColorMap{});
    spec.map = maps.parse(map);
    if (!spec.map) render.fail("color_map", "unknown map '" + map + "' (known: " + maps.listing() + ")");
  }
  if (render.has("color_range")) {
    const std::vector<double> range = render.number_array("color_range");
    if (range.size() != 2 || !(range[1] > range[0]))
      render.fail("color_range", "must be [low, high] with low < high (the field's units)");
    spec.range = std::array<double, 2>{range[0], range[1]};
  }
  spec.color_bar = render.boolean("color_bar", spec.color_bar);
  return spec;
}

OverlaySpec read_overlay(TableReader& render, const fem::Mesh& mesh) {
  OverlaySpec spec;
  spec.line = render.line_of("overlay_plot");
  spec.enabled = render.boolean("overlay", spec.enabled);
  if (render.has("overlay_plot")) {
    const std::string column = render.required_string("overlay_plot");
    const auto columns = choices_of(OverlayPlot{});
    spec.plot = columns.parse(column);
    if (!spec.plot) render.fail("overlay_plot", "unknown column '" + column + "' (known: " + columns.listing() + ")");
  }
  spec.nset = render.string("overlay_nset", "");
  using P = OverlayPlot;
  const bool mean_displacement = spec.plot == P::ux || spec.plot == P::uy || spec.plot == P::uz;
  if (mean_displacement && spec.nset.empty())
    render.fail("overlay_plot", "'" + std::string(choice_name(*spec.plot)) + "' is the mean over a node set: give overlay_nset");
  if (!spec.nset.empty()) {
    if (!mean_displacement) render.fail("overlay_nset", "only for overlay_plot = \"ux\", \"uy\" or \"uz\"");
    const std::vector<int>* set = mesh.find_node_set(spec.nset);
    if (!set || set->empty()) render.fail("overlay_nset", "unknown node set '" + spec.nset + "'");
  }
  return spec;
}

ShadingSpec read_shading(TableReader& render) {
  ShadingSpec spec;
  spec.fiber_highlight = render.number("fiber_highlight", spec.fiber_highlight);
  if (spec.fiber_highlight < 0.0 || spec.fiber_highlight > 1.0) render.fail("fiber_highlight", "must lie in [0, 1]");
  spec.contact_shadow = render.boolean("contact_shadow", spec.contact_shadow);
  return spec;
}

}  // namespace myofem::scene
