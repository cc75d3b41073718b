#include <cmath>

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

TendonSpec read_tendon(TableReader& table, const Scene& scene) {
  TendonSpec t;
  t.muscle = entry_muscle(scene, table);
  const std::optional<MuscleSpec>& fibers = scene.has_muscles() ? scene.muscles[t.muscle].fibers : scene.muscle;
  const double default_max_force = fibers ? fibers->max_isometric_force : 0.0;
  t.name = table.string("name", t.name);
  t.nodes = muscle_node_set(scene, table, t.muscle);
  if (t.name.empty()) t.name = table.required_string("nset");
  t.direction = table.required_vector3("direction");
  if (t.direction.norm() < 1e-12) table.fail("direction", "must not be zero");
  t.direction.normalize();
  t.rest_length = table.positive_number("rest_length");
  t.slack = table.number("slack", t.slack);
  if (!(std::abs(t.slack) < t.rest_length)) table.fail("slack", "must lie in (-rest_length, rest_length)");
  t.max_force = table.positive_number("max_force", default_max_force);
  if (!(t.max_force > 0.0))
    table.fail("max_force", scene.has_muscles() ? "missing: give max_force or the muscle's [muscles.fibers] max_isometric_force"
                                                : "missing: give max_force or a [muscle] max_isometric_force");
  if (table.has("motion")) {
    t.motion_times.clear();
    t.motion_offsets.clear();
    for (const auto& knot : table.knots("motion", 3)) {
      t.motion_times.push_back(knot[0]);
      t.motion_offsets.emplace_back(knot[1], knot[2], knot[3]);
    }
  }
  t.measure = table.boolean("measure", t.measure);
  return t;
}

QuickReleaseSpec read_quick_release(TableReader& table, double duration) {
  QuickReleaseSpec q;
  q.release_time = table.positive_number("release_time", q.release_time);
  q.shortening = table.positive_number("shortening", q.shortening);
  q.release_duration = table.positive_number("release_duration", q.release_duration);
  if (q.release_time + q.release_duration >= duration)
    table.fail("release_time", "the release must end before [simulation] duration");
  return q;
}

}  // namespace myofem::scene
