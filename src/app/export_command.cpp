#include "app/export_command.hpp"

#include <cctype>
#include <filesystem>

#include "app/cache_match.hpp"
#include "app/frame_assembly.hpp"
#include "app/prepare_model.hpp"
#include "io/obj_writer.hpp"
#include "io/point_cache.hpp"
#include "io/trajectory_cache.hpp"
#include "io/vtk_series.hpp"
#include "model/model.hpp"
#include "model/muscles_dynamics.hpp"
#include "scene/scene.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::app {

namespace {

namespace fs = std::filesystem;

/// The scene file's stem with anything but [A-Za-z0-9_.-] replaced, for file and object names.
std::string safe_stem(const std::string& path) {
  std::string stem = fs::path(path).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  return stem.empty() ? std::string("myofem") : stem;
}

void export_surfaces(const ExportRequest& request, const scene::Scene& scene, const io::TrajectoryCache& cache,
                     std::ostream& log) {
  const FrameAssembly assembly(scene);
  // what render draws: the surfaces, then the mesh's outer faces where they are drawn
  if (assembly.num_surfaces() == 0 && !assembly.draws_mesh_surface())
    throw InputError(request.scene_path, 0,
                     "export --obj/--pc2/--mdd: the scene has no [[surface]] and [render] mesh_surface is off");
  const embed::SurfaceVertices rest_nodes = scene.mesh.nodes;
  if (!request.obj.empty()) {
    std::vector<io::ObjPart> parts;
    for (std::size_t i = 0; i < assembly.num_surfaces(); ++i) {
      const auto& mesh = assembly.surface_mesh(i);
      parts.push_back({fs::path(scene.surfaces[i].file).stem().string(), mesh.vertices.cast<float>(), mesh.triangles});
    }
    if (assembly.draws_mesh_surface())
      parts.push_back({"mesh_surface", assembly.mesh_surface_vertices(rest_nodes).cast<float>(),
                       assembly.mesh_surface_triangles()});
    io::write_obj(request.obj, safe_stem(request.scene_path), parts);
    log << "wrote " << request.obj << "\n";
  }
  if (request.pc2.empty() && request.mdd.empty()) return;
  std::vector<io::FloatVertices> frames;
  for (const auto& sample : cache.frames) {
    const embed::SurfaceVertices nodes = assembly.node_positions(sample);
    std::vector<embed::SurfaceVertices> surfaces;
    Eigen::Index total = 0;
    for (std::size_t i = 0; i < assembly.num_surfaces(); ++i) {
      surfaces.push_back(assembly.surface_vertices(i, nodes, assembly.joint_transform(sample)));
      total += surfaces.back().rows();
    }
    if (assembly.draws_mesh_surface()) {
      surfaces.push_back(assembly.mesh_surface_vertices(nodes));
      total += surfaces.back().rows();
    }
    io::FloatVertices all(total, 3);
    Eigen::Index row = 0;
    for (const auto& s : surfaces) {
      all.middleRows(row, s.rows()) = s.cast<float>();
      row += s.rows();
    }
    frames.push_back(std::move(all));
  }
  if (!request.pc2.empty()) {
    io::write_pc2(request.pc2, frames, 0.0f, 1.0f);
    log << "wrote " << request.pc2 << " (" << frames.size() << " frames of " << frames.front().rows() << " vertices)\n";
  }
  if (!request.mdd.empty()) {
    io::write_mdd(request.mdd, frames, cache.header.frame_times);
    log << "wrote " << request.mdd << " (" << frames.size() << " frames of " << frames.front().rows() << " vertices)\n";
  }
}

std::string vtu_name(const std::string& stem, std::size_t frame) {
  std::string index = std::to_string(frame);
  if (index.size() < 4) index.insert(0, 4 - index.size(), '0');
  return stem + "_" + index + ".vtu";
}

void export_vtu(const ExportRequest& request, const scene::Scene& scene, const model::Model& model,
                const io::TrajectoryCache& cache, std::ostream& log) {
  const int num_fibers = model::num_fibers(model);
  if (static_cast<std::uint32_t>(num_fibers) != cache.header.num_fibers)
    throw InputError(request.from_cache, 0, "the cache has " + std::to_string(cache.header.num_fibers) + " fibers, the scene " +
                                                std::to_string(num_fibers));
  std::error_code ec;
  fs::create_directories(request.vtu_dir, ec);
  if (!fs::is_directory(request.vtu_dir)) throw InputError(request.vtu_dir, 0, "cannot create the output directory");

  io::VtuFrame frame;
  frame.hexes = &scene.mesh.elements;
  if (model.fibers)
    for (const auto& fiber : model.fibers->fibers()) frame.lines.emplace_back(fiber.node_a, fiber.node_b);
  for (std::size_t i = 0; i < model.muscles.size(); ++i)  // several muscles: theirs in order, on the union mesh
    if (const auto& fibers = model.muscles[i].fibers)
      for (const auto& fiber : fibers->fibers())
        frame.lines.emplace_back(fiber.node_a + model.muscle_first_nodes[i], fiber.node_b + model.muscle_first_nodes[i]);
  const std::size_t num_hexes = static_cast<std::size_t>(scene.mesh.num_elements());
  const Eigen::VectorXd reference = Eigen::Map<const Eigen::VectorXd>(scene.mesh.nodes.data(), scene.mesh.nodes.size());

  const std::string stem = safe_stem(request.scene_path);
  std::vector<std::pair<double, std::string>> datasets;
  for (std::size_t k = 0; k < cache.frames.size(); ++k) {
    const auto& sample = cache.frames[k];
    const Eigen::VectorXd points = reference + sample.displacement;
    frame.time = sample.time;
    frame.points = &points;
    frame.point_data = {{"displacement", &sample.displacement}, {"velocity", &sample.velocity}, {"nodal_force", &sample.force}};
    frame.cell_data = {
        {"fiber_force", std::vector<double>(num_hexes, 0.0),
         std::vector<double>(sample.fiber_force.data(), sample.fiber_force.data() + sample.fiber_force.size())},
        {"activation", std::vector<double>(num_hexes, 0.0), std::vector<double>(frame.lines.size(), sample.activation)}};
    const std::string name = vtu_name(stem, k);
    io::write_vtu((fs::path(request.vtu_dir) / name).string(), frame);
    datasets.emplace_back(sample.time, name);
  }
  const std::string pvd = (fs::path(request.vtu_dir) / (stem + ".pvd")).string();
  io::write_pvd(pvd, datasets);
  log << "wrote " << pvd << " (" << datasets.size() << " frames)\n";
}

}  // namespace

void run_export(const ExportRequest& request, std::ostream& log) {
  io::TrajectoryCache cache;
  Opening opening;
  opening.scene_path = request.scene_path;
  // every file before any is written: a bad --mdd does not leave an --obj behind
  opening.outputs = {request.obj, request.pc2, request.mdd};
  opening.check_scene = [&](const scene::Scene& scene) {
    MYOFEM_PROFILE_SCOPE("export.cache");
    cache = load_matching_cache(request.from_cache, scene);
  };
  opening.relaunch = false;  // nothing is assembled or integrated
  // the fibers only, for the .vtu: the operators (K, M, C) are not needed to write a cached clip
  if (!request.vtu_dir.empty()) opening.model_until = through_duration;
  opening.parts = model::ModelParts::summary;
  const Prepared prepared = prepare_model(opening);
  if (!request.obj.empty() || !request.pc2.empty() || !request.mdd.empty()) {
    MYOFEM_PROFILE_SCOPE("export.surfaces");
    export_surfaces(request, prepared.scene, cache, log);
  }
  if (!request.vtu_dir.empty()) {
    MYOFEM_PROFILE_SCOPE("export.vtu");
    export_vtu(request, prepared.scene, model_of(prepared), cache, log);
  }
}

}  // namespace myofem::app
