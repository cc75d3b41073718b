// The tables of a scene of several muscles: [[muscles]] (each with its own
// [muscles.mesh], [muscles.material] and [muscles.fibers]), their union as
// the scene's mesh, and [muscle_contact].

#include <algorithm>
#include <cctype>
#include <string>

#include "scene/table_readers.hpp"

namespace myofem::scene {

namespace {

/// The sub-table [muscles.<key>], read by `read` and finished; fails when a
/// required one is missing.
template <class Read>
void read_subtable(TableReader& entry, const std::string& key, bool required, Read read) {
  const toml::table* item = entry.subtable(key);
  if (!item) {
    if (required) entry.fail(key, "missing: each [[muscles]] entry has its own [muscles." + key + "]");
    return;
  }
  TableReader table(*item, entry.file(), "[muscles." + key + "]");
  read(table);
  table.finish();
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

}  // namespace

MuscleEntry read_muscle_entry(TableReader& table, const std::filesystem::path& scene_dir, const Scene& scene) {
  MuscleEntry m;
  m.line = table.line_of("name");
  m.name = table.required_string("name");
  if (m.name.empty()) table.fail("name", "must not be empty");
  if (m.name.find_first_of(" ,.\"") != std::string::npos)
    table.fail("name", "must not hold spaces, commas, dots or quotes (it names CSV columns and node sets)");
  for (const MuscleEntry& other : scene.muscles)
    if (upper(other.name) == upper(m.name)) table.fail("name", "another [[muscles]] entry is already named '" + other.name + "'");
  read_subtable(table, "mesh", true, [&](TableReader& t) { m.mesh = read_mesh(t, scene_dir, m.name); });
  read_subtable(table, "material", true, [&](TableReader& t) { read_material(t, m.material_model, m.material); });
  read_subtable(table, "fibers", false, [&](TableReader& t) { m.fibers = read_muscle(t, m.mesh); });
  return m;
}

fem::Mesh union_of_muscles(std::vector<MuscleEntry>& muscles) {
  fem::Mesh all;
  int num_nodes = 0, num_elements = 0;
  for (const MuscleEntry& m : muscles) {
    num_nodes += m.mesh.num_nodes();
    num_elements += m.mesh.num_elements();
  }
  all.nodes.resize(num_nodes, 3);
  all.elements.resize(num_elements, fem::hex20::num_nodes);
  int node = 0, element = 0;
  for (MuscleEntry& m : muscles) {
    m.first_node = node;
    m.first_element = element;
    all.nodes.middleRows(node, m.mesh.num_nodes()) = m.mesh.nodes;
    all.elements.middleRows(element, m.mesh.num_elements()) = m.mesh.elements.array() + node;
    all.node_ids.insert(all.node_ids.end(), m.mesh.node_ids.begin(), m.mesh.node_ids.end());
    all.element_ids.insert(all.element_ids.end(), m.mesh.element_ids.begin(), m.mesh.element_ids.end());
    all.unused_node_ids.insert(all.unused_node_ids.end(), m.mesh.unused_node_ids.begin(), m.mesh.unused_node_ids.end());
    const std::string prefix = upper(m.name);
    for (const auto& [name, members] : m.mesh.node_sets) {
      std::vector<int>& set = all.node_sets[prefix + "." + name];
      for (int n : members) set.push_back(n + node);
    }
    for (const auto& [name, members] : m.mesh.element_sets) {
      std::vector<int>& set = all.element_sets[prefix + "." + name];
      for (int e : members) set.push_back(e + element);
    }
    std::vector<int>& own = all.node_sets[prefix];
    for (int n = 0; n < m.mesh.num_nodes(); ++n) own.push_back(node + n);
    node += m.mesh.num_nodes();
    element += m.mesh.num_elements();
  }
  return all;
}

MuscleContactSpec read_muscle_contact(TableReader& table) {
  MuscleContactSpec c;
  c.line = table.line_of("stiffness");
  c.law.stiffness = table.positive_number("stiffness");
  c.law.margin = table.number("margin", c.law.margin);
  if (c.law.margin < 0.0) table.fail("margin", "must be >= 0");
  c.damping = table.number("damping", c.damping);
  if (c.damping < 0.0) table.fail("damping", "must be >= 0");
  const bool blend_given = table.has("blend");
  c.blend = table.number("blend", c.blend);
  if (blend_given && c.blend < 0.0) table.fail("blend", "must be >= 0 (0: the closest triangle alone)");
  c.surfaces = table.boolean("surfaces", c.surfaces);
  return c;
}

}  // namespace myofem::scene
