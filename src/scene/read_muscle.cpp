#include <cmath>
#include <string>

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }
double radians(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace

MuscleSpec read_muscle(TableReader& table, const fem::Mesh& mesh) {
  MuscleSpec m;
  m.max_isometric_force = table.positive_number("max_isometric_force");
  m.elements = element_set(mesh, table, "elements");
  if (table.is_array("fiber_direction")) {
    m.fiber_axis = table.required_vector3("fiber_direction");
    if (m.fiber_axis->norm() < 1e-12) table.fail("fiber_direction", "must not be zero");
  } else {
    const auto directions = choices_of(m.fiber_direction);
    const auto direction =
        directions.parse(table.string("fiber_direction", std::string(directions.name(m.fiber_direction))));
    if (direction)
      m.fiber_direction = *direction;
    else
      table.fail("fiber_direction", "must be \"xi\", \"eta\" or \"zeta\" (the elements' natural direction) or a "
                                    "world direction [x, y, z]");
  }
  if (table.has("fiber_length")) m.fiber_length = table.positive_number("fiber_length");
  m.fiber_force_split = table.choice("fiber_force_split", m.fiber_force_split);
  m.max_shortening_velocity = table.positive_number("max_shortening_velocity", m.max_shortening_velocity);
  const double pennation_deg = table.number("pennation_deg", degrees(m.pennation));
  if (pennation_deg < 0.0 || pennation_deg >= 90.0) table.fail("pennation_deg", "must lie in [0, 90)");
  m.pennation = radians(pennation_deg);
  m.force_velocity = table.boolean("force_velocity", m.force_velocity);
  if (table.has("activation")) {
    m.activation_times.clear();
    m.activation_values.clear();
    for (const auto& knot : table.knots("activation", 1)) {
      if (knot[1] < 0.0 || knot[1] > 1.0) table.fail("activation", "activation values must lie in [0, 1]");
      m.activation_times.push_back(knot[0]);
      m.activation_values.push_back(knot[1]);
    }
  }
  m.activation_dynamics = table.boolean("activation_dynamics", m.activation_dynamics);
  m.activation_time = table.positive_number("activation_time", m.activation_time);
  m.deactivation_time = table.positive_number("deactivation_time", m.deactivation_time);
  return m;
}

}  // namespace myofem::scene
