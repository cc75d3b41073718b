#include "cage/cage_job.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <sstream>

#include "cage/section_fit.hpp"
#include "muscle/fiber_bundle.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"

namespace myofem::cage {

namespace {

constexpr double attach_fraction = 0.2;  // of the mean section width

std::string trimmed(const std::string& text) {
  const auto b = text.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return text.substr(b, text.find_last_not_of(" \t") - b + 1);
}

/// A finite number and nothing else, or nothing.
std::optional<double> number(const std::string& text) {
  const std::string t = trimmed(text);
  if (t.empty()) return std::nullopt;
  std::istringstream in(t);
  double value;
  in >> value;
  if (in.fail() || !in.eof() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

LengthUnit length_unit(const std::string& name, const std::string& where) {
  if (name == "mm") return {"mm", 0.1};
  if (name == "cm") return {"cm", 1.0};
  if (name == "m") return {"m", 100.0};
  throw InputError(where, 0, "unknown unit '" + name + "' (known: mm, cm, m)");
}

double default_attach_distance(const Cage& cage) {
  double sum = 0.0;
  for (const SectionLattice& level : cage.lattice.levels) {
    Eigen::Vector2d lower = Eigen::Vector2d::Constant(INFINITY), upper = -lower;
    for (const auto& node : level.nodes) {
      lower = lower.cwiseMin(node);
      upper = upper.cwiseMax(node);
    }
    sum += (upper - lower).maxCoeff();
  }
  return attach_fraction * sum / static_cast<double>(cage.lattice.levels.size());
}

void check_bricks(const Eigen::Vector3i& bricks, const std::string& where, int line) {
  for (int d = 0; d < 2; ++d)
    if (bricks[d] < 1 || bricks[d] > max_bricks_across)
      throw InputError(where, line, "bricks across must be whole numbers from 1 to " + std::to_string(max_bricks_across));
  if (bricks[2] < 1 || bricks[2] > max_bricks_along)
    throw InputError(where, line, "bricks along must be a whole number from 1 to " + std::to_string(max_bricks_along));
}

Eigen::Vector3i parse_bricks(const std::string& text, const std::string& option) {
  Eigen::Vector3i bricks;
  std::size_t at = 0;
  for (int d = 0; d < 3; ++d) {
    const std::size_t end = d < 2 ? text.find_first_of("xX", at) : text.size();
    const std::optional<double> value = end == std::string::npos ? std::nullopt : number(text.substr(at, end - at));
    if (!value || *value != std::floor(*value) || std::abs(*value) > 1e6)
      throw InputError(option, 0, "'" + text + "' is not AxBxC (three whole numbers, e.g. 2x2x6)");
    bricks[d] = static_cast<int>(*value);
    at = end + 1;
  }
  check_bricks(bricks, option);
  return bricks;
}

Eigen::Vector3d parse_direction(const std::string& text, const std::string& option) {
  Eigen::Vector3d direction;
  std::size_t at = 0;
  for (int d = 0; d < 3; ++d) {
    const std::size_t end = d < 2 ? text.find(',', at) : text.size();
    const std::optional<double> value = end == std::string::npos ? std::nullopt : number(text.substr(at, end - at));
    if (!value) throw InputError(option, 0, "'" + text + "' is not x,y,z (three numbers)");
    direction[d] = *value;
    at = end + 1;
  }
  if (!(direction.norm() > 1e-12)) throw InputError(option, 0, "the direction must not be zero");
  return direction.normalized();
}

AttachmentSpec parse_attachment(const std::string& text, const std::string& option) {
  AttachmentSpec spec;
  spec.file = text;
  // FILE:DIST when what follows the last ':' is a number (a file name may hold ':' too)
  const std::size_t colon = text.rfind(':');
  if (colon != std::string::npos) {
    if (const std::optional<double> distance = number(text.substr(colon + 1))) {
      if (!(*distance > 0.0)) throw InputError(option, 0, "the distance in '" + text + "' must be > 0 (cm)");
      spec.file = text.substr(0, colon);
      spec.distance = *distance;
    }
  }
  if (spec.file.empty()) throw InputError(option, 0, "'" + text + "' names no bone file (BONE[:DIST])");
  return spec;
}

CagedMuscle run_cage_job(const CageJob& job) {
  const auto start = std::chrono::steady_clock::now();
  CagedMuscle out;
  out.surface = embed::load_surface(job.surface, job.unit.to_cm);
  progress::report(1.0);
  out.cage = build_cage(out.surface, job.surface, job.options);
  progress::report(2.0);

  std::vector<std::string> taken;
  for (const auto& [name, members] : out.cage.mesh.node_sets) taken.push_back(name);
  for (const AttachmentSpec& spec : job.attachments) {
    embed::TriangleMesh bone = embed::load_surface(spec.file, job.unit.to_cm);
    const double distance = spec.distance ? *spec.distance : default_attach_distance(out.cage);
    const std::string nset = node_set_name(spec.file, taken);
    BoneAttachment attachment = attach_to_bone(out.cage.mesh, bone, distance, nset, spec.file);
    if (attachment.nodes.empty()) {
      std::ostringstream why;
      why.precision(3);
      why << "no cage node lies within " << distance << " cm of this bone (the nearest is " << attachment.nearest
          << " cm away; give a distance: --attach " << spec.file << ":DIST)";
      throw InputError(spec.file, 0, why.str());
    }
    taken.push_back(nset);
    out.cage.mesh.node_sets[nset] = attachment.nodes;
    out.bones.push_back(std::move(attachment));
    out.bone_surfaces.push_back(std::move(bone));
    progress::report(2.0 + static_cast<double>(out.bones.size()));
  }

  if (job.fiber_direction) {
    std::vector<int> elements(static_cast<std::size_t>(out.cage.mesh.num_elements()));
    for (std::size_t e = 0; e < elements.size(); ++e) elements[e] = static_cast<int>(e);
    const std::vector<int> along = muscle::natural_directions_along(out.cage.mesh, elements, *job.fiber_direction);
    double sum = 0.0;
    for (std::size_t e = 0; e < elements.size(); ++e) {
      // the mean direction of the element's four edges along its fibers
      const fem::hex20::NodeCoords x = out.cage.mesh.element_coords(static_cast<int>(e));
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int edge : fem::hex20::edges_along[along[e]]) {
        const fem::hex20::Edge& ed = fem::hex20::edges[edge];
        mean += (x.row(ed.second) - x.row(ed.first)).transpose().normalized();
      }
      const double c = std::min(1.0, std::abs(mean.normalized().dot(*job.fiber_direction)));
      sum += std::acos(c) * 180.0 / M_PI;
    }
    out.fiber_angle_deg = sum / static_cast<double>(elements.size());
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace myofem::cage
