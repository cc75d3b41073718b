#include <cmath>
#include <string>

#include "fem/box_mesh.hpp"
#include "fem/inp_reader.hpp"
#include "scene/cage_mesh_table.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

fem::Mesh read_mesh(TableReader& table, const std::filesystem::path& scene_dir, const std::string& muscle) {
  if (table.has("file")) {
    const std::filesystem::path path = table.existing_file("file", scene_dir, "mesh file");
    fem::Mesh mesh = fem::read_inp(path.string());
    mesh.source_file = path.string();
    return mesh;
  }
  const std::string generator = table.string("generator", "");
  if (generator.empty()) table.fail("file", "missing: give a mesh file or generator = \"box\" or \"cage\"");
  if (generator == "cage") return read_cage_mesh(table, scene_dir, muscle);
  if (generator != "box") table.fail("generator", "unknown generator '" + generator + "' (known: box, cage)");
  const Eigen::Vector3d size = table.required_vector3("size");
  if ((size.array() <= 0.0).any()) table.fail("size", "every edge length must be > 0");
  const Eigen::Vector3d divisions = table.required_vector3("divisions");
  for (int d = 0; d < 3; ++d)
    if (divisions[d] < 1 || divisions[d] != std::floor(divisions[d]) || divisions[d] > 1000)
      table.fail("divisions", "must be three whole numbers from 1 to 1000");
  // about 2.5 million DOF, whose matrices and factor take several GB: a
  // larger box would fail (or be killed) for want of memory
  constexpr double max_bricks = 2e5;
  if (divisions.prod() > max_bricks)
    table.fail("divisions", std::to_string(static_cast<long long>(divisions.prod())) +
                                " bricks in all; at most 200000");
  const Eigen::Vector3d origin = table.vector3("origin", Eigen::Vector3d::Zero());
  fem::Mesh mesh = fem::generate_box(size, divisions.cast<int>(), origin);
  mesh.source_file = table.file();
  return mesh;
}

}  // namespace myofem::scene
