#include "scene/cage_mesh_table.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cage/cage_cache.hpp"
#include "util/errors.hpp"

namespace myofem::scene {

namespace fs = std::filesystem;

fem::Mesh read_cage_mesh(TableReader& table, const fs::path& scene_dir, const std::string& muscle) {
  cage::CageJob job;
  job.surface = table.existing_file("surface", scene_dir, "surface file").string();
  try {
    job.unit = cage::length_unit(table.string("unit", "cm"), "");
  } catch (const InputError& e) {
    table.fail("unit", e.reason());
  }
  if (table.has("bricks")) {
    const std::vector<double> b = table.number_array("bricks");
    if (b.size() != 3) table.fail("bricks", "must be [across, across, along]: three whole numbers");
    Eigen::Vector3i bricks;
    for (int d = 0; d < 3; ++d) {
      if (b[d] != std::floor(b[d]) || std::abs(b[d]) > 1e6) table.fail("bricks", "must be three whole numbers");
      bricks[d] = static_cast<int>(b[d]);
    }
    try {
      cage::check_bricks(bricks, "");
    } catch (const InputError& e) {
      table.fail("bricks", e.reason());
    }
    job.options.bricks = bricks;
  }
  for (const toml::table* item : table.table_array("attach")) {
    TableReader bone(*item, table.file(), "[mesh] attach");
    cage::AttachmentSpec spec;
    spec.file = bone.existing_file("file", scene_dir, "bone file").string();
    if (bone.has("distance")) spec.distance = bone.positive_number("distance");
    bone.finish();
    job.attachments.push_back(spec);
  }

  const fs::path scene(table.file());
  // one cache per caged muscle: several sharing one file would rebuild each other's at every load
  const std::string stem = scene.stem().string() + (muscle.empty() ? "" : "." + muscle);
  const std::string cache = (scene.parent_path() / (stem + ".cage.inp")).string();
  try {
    cage::CachedCage cached = cage::cached_cage(job, cache);
    for (const std::string& warning : cached.warnings)
      std::cerr << "warning: " << table.file() << ":" << table.line_of("surface") << ": " << warning << "\n";
    return std::move(cached.mesh);
  } catch (const InputError& e) {
    const std::string where = e.where().file.empty() ? "" : fs::path(e.where().file).filename().string() + ": ";
    table.fail(e.where().file == job.surface ? "surface" : "attach", where + e.reason());
  } catch (const SolverError& e) {
    table.fail("surface", e.what());
  }
}

}  // namespace myofem::scene
