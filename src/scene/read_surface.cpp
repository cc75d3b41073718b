#include <string>

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

SurfaceSpec read_surface(TableReader& table, const std::filesystem::path& scene_dir, const Scene& scene) {
  SurfaceSpec surface;
  surface.line = table.line_of("file");
  surface.name = table.string("name", surface.name);
  for (const auto& other : scene.surfaces)
    if (!surface.name.empty() && other.name == surface.name)
      table.fail("name", "another [[surface]] is already named '" + surface.name + "'");
  surface.file = table.existing_file("file", scene_dir, "surface file").string();
  surface.color = table.color("color", surface.color);
  surface.specular = table.number("specular", surface.specular);
  surface.embedded = table.boolean("embedded", surface.embedded);
  surface.tolerance = table.positive_number("tolerance", surface.tolerance);
  surface.scale = table.positive_number("scale", surface.scale);
  surface.body = table.string("body", surface.body);
  // in a scene of several muscles an embedded surface says which it rides on
  if (surface.embedded)
    surface.muscle = entry_muscle(scene, table);
  else if (table.has("muscle"))
    table.fail("muscle", "only an embedded surface rides on a muscle (this one is a prop: embedded = false)");
  if (!surface.body.empty()) {
    if (!scene.joint || scene.joint->name != surface.body)
      table.fail("body", "no [joint] named '" + surface.body + "' (body = the joint's name)");
    if (surface.embedded) table.fail("body", "only a prop (embedded = false) rides on a joint's body");
  }
  return surface;
}

}  // namespace myofem::scene
