#include "app/cage_command.hpp"

#include <filesystem>
#include <sstream>

#include "cage/cage_job.hpp"
#include "cage/cage_report.hpp"
#include "cage/deck_writer.hpp"
#include "cage/scene_writer.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"

namespace myofem::app {

namespace {

namespace fs = std::filesystem;

/// `path` as the scene in `dir` names it: relative where it can be.
std::string relative_to(const std::string& dir, const std::string& path) {
  const fs::path target = fs::absolute(path).lexically_normal();
  const fs::path relative = target.lexically_relative(fs::absolute(dir).lexically_normal());
  return relative.empty() ? target.string() : relative.generic_string();
}

}  // namespace

void run_cage(const CageRequest& request, std::ostream& out, std::ostream& log) {
  cage::CageJob job;
  job.surface = request.surface;
  job.unit = cage::length_unit(request.unit, "--unit");
  if (!request.bricks.empty()) job.options.bricks = cage::parse_bricks(request.bricks, "--bricks");
  if (!request.fiber_direction.empty())
    job.fiber_direction = cage::parse_direction(request.fiber_direction, "--fiber-direction");
  for (const std::string& spec : request.attach) job.attachments.push_back(cage::parse_attachment(spec, "--attach"));
  const fs::path dir(request.output_dir);
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(request.output_dir, 0, "exists and is not a directory");

  const cage::CagedMuscle muscle = [&] {
    // the surface loaded, caged, then each bone attached
    const progress::Task task("cage", 2.0 + static_cast<double>(job.attachments.size()), "stages", log);
    return cage::run_cage_job(job);
  }();
  for (const std::string& warning : muscle.cage.warnings) log << "warning: " << warning << "\n";

  // both files made in memory first: a refusal above leaves DIR untouched
  std::ostringstream deck;
  std::ostringstream header;
  header.precision(4);
  header << muscle.cage.mesh.num_nodes() << " nodes, " << muscle.cage.mesh.num_elements()
         << " C3D20 elements, cm; cage volume " << muscle.cage.cage_volume << " cm^3 = "
         << muscle.cage.cage_volume / muscle.cage.surface_volume << " x the surface's";
  cage::write_deck(muscle.cage.mesh,
                   {"cage of " + fs::path(request.surface).filename().string() + ", written by myofem cage", header.str()},
                   cage::muscle_set, deck);
  cage::ScenePaths paths;
  paths.deck = "cage.inp";
  paths.surface = relative_to(request.output_dir, request.surface);
  for (const auto& bone : job.attachments) paths.bones.push_back(relative_to(request.output_dir, bone.file));
  paths.title = fs::path(request.surface).filename().string();
  const std::string scene = cage::cage_scene(muscle, job, paths);

  std::error_code error;
  fs::create_directories(dir, error);
  if (!fs::is_directory(dir)) throw InputError(request.output_dir, 0, "cannot create the output directory");
  write_file_atomically((dir / "cage.inp").string(), [&](std::ostream& file) { file << deck.str(); });
  write_file_atomically((dir / "scene.toml").string(), [&](std::ostream& file) { file << scene; });
  out << cage::cage_report(muscle, job) << "\n";
}

}  // namespace myofem::app
