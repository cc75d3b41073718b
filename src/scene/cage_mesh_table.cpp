#include "scene/cage_mesh_table.hpp"

#include <filesystem>
#include <iostream>

#include "cage/cage_cache.hpp"
#include "util/errors.hpp"

namespace myofem::scene {

namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& name, const std::string& scene_dir) {
  return fs::path(name).is_absolute() ? name : (fs::path(scene_dir) / name).string();
}

}  // namespace

fem::Mesh read_cage_mesh(TableReader& table, const toml::table& raw, const std::string& scene_dir) {
  cage::CageJob job;
  job.surface = resolve(table.required_string("surface"), scene_dir);
  if (!fs::exists(job.surface)) table.fail("surface", "surface file '" + job.surface + "' does not exist");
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
  if (table.has("attach")) {
    const toml::array* list = raw.get("attach")->as_array();
    if (!list) table.fail("attach", "must be an array of { file = \"bone.obj\", distance = cm } tables");
    for (const auto& item : *list) {
      const toml::table* bone = item.as_table();
      if (!bone) table.fail("attach", "must be an array of { file = \"bone.obj\", distance = cm } tables");
      cage::AttachmentSpec spec;
      for (const auto& [key, value] : *bone) {
        if (key.str() == "file" && value.is_string()) {
          spec.file = resolve(value.as_string()->get(), scene_dir);
        } else if (key.str() == "distance" && value.is_number()) {
          const double d = value.value<double>().value_or(0.0);
          if (!(d > 0.0) || !std::isfinite(d)) table.fail("attach", "distance must be > 0 (cm)");
          spec.distance = d;
        } else {
          table.fail("attach", "unknown key '" + std::string(key.str()) + "' in an attachment (known: file, distance)");
        }
      }
      if (spec.file.empty()) table.fail("attach", "an attachment needs file = \"bone.obj\"");
      if (!fs::exists(spec.file)) table.fail("attach", "bone file '" + spec.file + "' does not exist");
      job.attachments.push_back(spec);
    }
    table.number_array_used("attach");
  }

  const fs::path scene(table.file());
  const std::string cache = (scene.parent_path() / (scene.stem().string() + ".cage.inp")).string();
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
