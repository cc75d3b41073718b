#include "scene/table_reader.hpp"

#include <cmath>
#include <sstream>

namespace myofem::scene {

namespace {

int line_of_node(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

/// A TOML number (integer or float) as a double.
std::optional<double> as_number(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

}  // namespace

TableReader::TableReader(const toml::table& table, std::string file, std::string name)
    : m_table(table), m_file(std::move(file)), m_name(std::move(name)) {}

bool TableReader::has(const std::string& key) const { return m_table.contains(key); }

bool TableReader::is_array(const std::string& key) const {
  const toml::node* node = m_table.get(key);
  return node && node->is_array();
}

bool TableReader::is_boolean(const std::string& key) const {
  const toml::node* node = m_table.get(key);
  return node && node->is_boolean();
}

const toml::node* TableReader::get(const std::string& key) {
  m_used.insert(key);
  return m_table.get(key);
}

int TableReader::line_of(const std::string& key) const {
  if (const auto* node = m_table.get(key)) return line_of_node(*node);
  return static_cast<int>(m_table.source().begin.line);
}

void TableReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(m_file, line_of(key), m_name + " " + key + ": " + what);
}

double TableReader::required_number(const std::string& key) {
  const auto* node = get(key);
  if (!node) fail(key, "missing (a number is required)");
  const auto value = as_number(*node);
  if (!value) fail(key, "must be a number");
  if (!std::isfinite(*value)) fail(key, "must be finite");
  return *value;
}

double TableReader::number(const std::string& key, double fallback) {
  return has(key) ? required_number(key) : (m_used.insert(key), fallback);
}

double TableReader::positive_number(const std::string& key) {
  const double value = required_number(key);
  if (!(value > 0.0)) fail(key, "must be > 0");
  return value;
}

double TableReader::positive_number(const std::string& key, double fallback) {
  return has(key) ? positive_number(key) : (m_used.insert(key), fallback);
}

long TableReader::integer(const std::string& key, long fallback) {
  const auto* node = get(key);
  if (!node) return fallback;
  const auto* i = node->as_integer();
  if (!i) fail(key, "must be an integer");
  return static_cast<long>(i->get());
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const auto* node = get(key);
  if (!node) return fallback;
  const auto* b = node->as_boolean();
  if (!b) fail(key, "must be true or false");
  return b->get();
}

std::string TableReader::required_string(const std::string& key) {
  const auto* node = get(key);
  if (!node) fail(key, "missing (a string is required)");
  const auto* s = node->as_string();
  if (!s) fail(key, "must be a string");
  return s->get();
}

std::string TableReader::string(const std::string& key, const std::string& fallback) {
  return has(key) ? required_string(key) : (m_used.insert(key), fallback);
}

Eigen::Vector3d TableReader::parse_vector3(const std::string& key, const toml::node& node) const {
  const auto* array = node.as_array();
  if (!array || array->size() != 3) fail(key, "must be an array of 3 numbers");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    const auto value = as_number(*array->get(i));
    if (!value || !std::isfinite(*value)) fail(key, "must be an array of 3 numbers");
    out[i] = *value;
  }
  return out;
}

Eigen::Vector3d TableReader::required_vector3(const std::string& key) {
  const auto* node = get(key);
  if (!node) fail(key, "missing (an array of 3 numbers is required)");
  return parse_vector3(key, *node);
}

Eigen::Vector3d TableReader::vector3(const std::string& key, const Eigen::Vector3d& fallback) {
  return has(key) ? required_vector3(key) : (m_used.insert(key), fallback);
}

Eigen::Vector3d TableReader::color(const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d value = vector3(key, fallback);
  if ((value.array() < 0.0).any() || (value.array() > 1.0).any())
    fail(key, "must be three numbers in [0, 1] (RGB)");
  return value;
}

std::vector<double> TableReader::number_array(const std::string& key) {
  const auto* node = get(key);
  if (!node) fail(key, "missing (an array of numbers is required)");
  const auto* array = node->as_array();
  if (!array || array->empty()) fail(key, "must be a non-empty array of numbers");
  std::vector<double> out;
  for (const auto& item : *array) {
    const auto value = as_number(item);
    if (!value || !std::isfinite(*value)) fail(key, "must be an array of numbers");
    out.push_back(*value);
  }
  return out;
}

std::vector<std::vector<double>> TableReader::knots(const std::string& key, std::size_t width) {
  const auto* node = get(key);
  const auto* array = node ? node->as_array() : nullptr;
  if (!array || array->empty()) fail(key, "must be an array of [time, ...] knots");
  std::vector<std::vector<double>> rows;
  for (const auto& item : *array) {
    const auto* row = item.as_array();
    if (!row || row->size() != width + 1) fail(key, "each knot must be [time_s, " + std::to_string(width) + " value(s)]");
    std::vector<double> values;
    for (const auto& v : *row) {
      const auto number = v.value<double>();
      if (!number || !std::isfinite(*number)) fail(key, "knots must hold numbers");
      values.push_back(*number);
    }
    if (!rows.empty() && !(values[0] > rows.back()[0])) fail(key, "knot times must increase");
    rows.push_back(values);
  }
  return rows;
}

std::vector<std::string> TableReader::string_array(const std::string& key, const std::string& what) {
  const auto* node = get(key);
  const auto* array = node ? node->as_array() : nullptr;
  if (!array) fail(key, what);
  std::vector<std::string> out;
  for (const auto& item : *array) {
    const auto* text = item.as_string();
    if (!text) fail(key, what);
    out.push_back(text->get());
  }
  return out;
}

std::filesystem::path TableReader::existing_file(const std::string& key, const std::filesystem::path& scene_dir,
                                                 const std::string& kind) {
  namespace fs = std::filesystem;
  const std::string name = required_string(key);
  const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : scene_dir / name;
  if (!fs::exists(path)) fail(key, kind + " '" + path.string() + "' does not exist");
  return path;
}

std::string TableReader::text() const {
  std::ostringstream out;
  out << m_table;
  return out.str();
}

const toml::table* TableReader::subtable(const std::string& key) {
  const auto* node = get(key);
  if (!node) return nullptr;
  const auto* table = node->as_table();
  if (!table) fail(key, "must be a table");
  return table;
}

std::vector<const toml::table*> TableReader::table_array(const std::string& key) {
  std::vector<const toml::table*> out;
  const auto* node = get(key);
  if (!node) return out;
  const auto* array = node->as_array();
  if (!array) fail(key, "must be an array of tables [[" + key + "]]");
  for (const auto& item : *array) {
    const auto* table = item.as_table();
    if (!table) fail(key, "must be an array of tables [[" + key + "]]");
    out.push_back(table);
  }
  return out;
}

void TableReader::finish() const {
  for (const auto& [key, node] : m_table) {
    const std::string name(key.str());
    if (!m_used.count(name))
      throw InputError(m_file, line_of_node(node), "unknown key '" + name + "' in " + m_name);
  }
}

}  // namespace myofem::scene
