#include "cage/cage_report.hpp"

#include <iomanip>
#include <sstream>

#include "cage/scene_writer.hpp"
#include "util/number_format.hpp"

namespace myofem::cage {

namespace {

std::string number(double value) { return format_number(value, 6); }

}  // namespace

std::string json_string(const std::string& text) {
  std::ostringstream out;
  out << '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') out << '\\' << c;
    else if (static_cast<unsigned char>(c) < 0x20) out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
    else out << c;
  }
  out << '"';
  return out.str();
}

std::string cage_report(const CagedMuscle& muscle, const CageJob& job) {
  const Cage& c = muscle.cage;
  std::ostringstream out;
  out << "{\"surface\": " << json_string(job.surface) << ", \"unit\": " << json_string(job.unit.name)
      << ", \"vertices\": " << c.num_vertices << ", \"triangles\": " << c.num_triangles << ", \"holes\": " << c.num_holes
      << ", \"bricks\": [" << c.bricks[0] << ", " << c.bricks[1] << ", " << c.bricks[2] << "]"
      << ", \"nodes\": " << c.mesh.num_nodes() << ", \"elements\": " << c.mesh.num_elements()
      << ", \"dofs\": " << c.mesh.num_dofs() << ", \"length_cm\": " << number(c.length)
      << ", \"surface_volume_cm3\": " << number(c.surface_volume) << ", \"cage_volume_cm3\": " << number(c.cage_volume)
      << ", \"volume_ratio\": " << number(c.cage_volume / c.surface_volume)
      << ", \"worst_scaled_jacobian\": " << number(c.worst_scaled_jacobian)
      << ", \"min_jacobian_cm3\": " << number(c.min_jacobian) << ", \"vertices_outside\": " << c.num_outside
      << ", \"pushes\": " << c.num_pushes << ", \"node_sets\": {";
  bool first = true;
  for (const auto& [name, members] : c.mesh.node_sets) {
    out << (first ? "" : ", ") << json_string(name) << ": " << members.size();
    first = false;
  }
  out << "}";
  if (job.fiber_direction) out << ", \"fiber_angle_deg\": " << number(muscle.fiber_angle_deg);
  out << ", \"max_isometric_force_dyn\": " << number(scene_numbers(muscle).max_isometric_force)
      << ", \"build_seconds\": " << number(muscle.seconds) << ", \"warnings\": [";
  for (std::size_t w = 0; w < c.warnings.size(); ++w) out << (w ? ", " : "") << json_string(c.warnings[w]);
  out << "]}";
  return out.str();
}

}  // namespace myofem::cage
