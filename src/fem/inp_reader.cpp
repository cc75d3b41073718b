#include "fem/inp_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fem/inp_syntax.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace myofem::fem {

namespace {

using namespace inp;

constexpr std::size_t element_entries = 1 + hex20::num_nodes;  // id + 20 nodes
// Abaqus puts at most 16 entries on a data line, so CalculiX reads a full
// line of an element that needs more as continued even without a comma.
constexpr std::size_t max_entries_per_line = 16;
constexpr int max_include_depth = 16;

/// Where a piece of text came from: file (index into the reader's list),
/// 1-based line, and the position in reading order over all files, so that of
/// several problems found at the end the first in the deck is reported.
struct Where {
  int file = 0;
  int line = 0;
  long order = 0;
};

/// One member of a set as written: an id (first == last) or a GENERATE range.
struct SetEntry {
  long first = 0;
  long last = 0;
  long step = 1;
  bool generated = false;
  Where where;
};

/// An id or range in *NSET / *ELSET data that must be checked once the whole
/// deck is read (sets may name nodes and elements defined later).
struct RefCheck {
  bool node = true;
  SetEntry entry;
};

enum class Block { none, node, element, skipped_element, nset, elset, other };

/// Ids sorted, with their row index, for GENERATE ranges.
using SortedIds = std::vector<std::pair<long, int>>;

/// Whether an element type is one Gmsh writes for lower-dimensional physical
/// groups (lines, faces, points): those blocks are skipped, not an error.
bool is_lower_dimensional(const std::string& type) {
  static const char* const prefixes[] = {"T2D", "T3D", "B3",  "CPS", "CPE",  "CAX",    "S3",   "S4",  "S6",
                                         "S8",  "M3D", "STRI", "DC2", "DC1", "SPRING", "MASS", "GAP"};
  for (const char* p : prefixes)
    if (type.compare(0, std::strlen(p), p) == 0) return true;
  return false;
}

bool looks_numeric(std::string_view token) {
  const char c = token.front();
  return std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
}

/// Calls f(index) for each id of `sorted` in the range, in id order.
template <class F>
void for_each_in_range(const SortedIds& sorted, const SetEntry& range, F f) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(range.first, INT_MIN));
  for (; it != sorted.end() && it->first <= range.last; ++it)
    if ((it->first - range.first) % range.step == 0) f(it->second);
}

bool any_in_range(const SortedIds& sorted, const SetEntry& range) {
  bool found = false;
  for_each_in_range(sorted, range, [&](int) { found = true; });
  return found;
}

SortedIds sorted_ids(const std::vector<long>& ids) {
  SortedIds sorted(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) sorted[i] = {ids[i], static_cast<int>(i)};
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::vector<int> sorted_unique(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

class InpReader {
 public:
  Mesh read(const std::string& path) {
    read_file(path, 0, nullptr);
    finish_element();
    return build();
  }

 private:
  void read_file(const std::string& path, int depth, const Where* included_from);
  void keyword_line(std::string_view text, const Where& where, int depth);
  void data_line(std::string_view text, const Where& where);
  void node_line(const Where& where);
  void element_line(bool continued, const Where& where);
  void skipped_element_line(bool continued, const Where& where);
  void set_line(const Where& where);
  void store_element();
  void finish_element();
  Mesh build();

  [[noreturn]] void fail(const Where& where, const std::string& what) const {
    throw InputError(m_files[where.file], where.line, what);
  }
  long to_long(std::string_view token, const Where& where) const;
  long to_id(std::string_view token, const Where& where, const char* what) const;
  double to_double(std::string_view token, const Where& where) const;
  std::string element_count_error() const {
    return "element " + std::to_string(m_pending[0]) + " has " + std::to_string(m_pending.size() - 1) +
           " nodes, C3D20 needs 20";
  }

  std::vector<std::string> m_files;
  std::vector<std::string_view> m_tokens;  // of the current data line, reused
  long m_order = 0;

  // The current keyword block.
  Block m_block = Block::none;
  std::string m_set;                            // set it adds to, "" for none
  std::vector<SetEntry>* m_entries = nullptr;  // that set's entries
  bool m_generate = false;
  bool m_skipped_continues = false;

  std::vector<long> m_node_ids;
  std::vector<double> m_coords;
  std::unordered_map<long, int> m_node_index;

  std::vector<long> m_element_ids;
  std::vector<long> m_element_nodes;  // 20 node ids per element
  std::vector<Where> m_element_where;
  std::unordered_map<long, int> m_element_index;
  std::vector<long> m_skipped_ids;  // of skipped lower-dimensional elements
  std::vector<long> m_pending;      // entries of an element not yet complete
  Where m_pending_where;

  std::map<std::string, std::vector<SetEntry>> m_nsets;
  std::map<std::string, std::vector<SetEntry>> m_elsets;
  std::set<std::string> m_skipped_elsets;  // ELSET= names of skipped blocks
  std::vector<RefCheck> m_checks;
};

void InpReader::read_file(const std::string& path, int depth, const Where* included_from) {
  std::error_code ec;
  const bool directory = std::filesystem::is_directory(path, ec);
  if (const std::string why = not_a_regular_file(path); !directory && !why.empty()) {
    if (included_from) fail(*included_from, "included file " + quote_token(path) + " " + why);
    throw InputError(path, 0, why);
  }
  std::ifstream in;
  if (!directory) in.open(path, std::ios::binary);
  if (!in.is_open()) {  // (an ifstream never opened does not test false)
    const std::string why = directory ? "is a directory" : "cannot be opened";
    if (included_from) fail(*included_from, "included file " + quote_token(path) + " " + why);
    throw InputError(path, 0, directory ? "is a directory, not a mesh deck" : "cannot open file");
  }
  const int file = static_cast<int>(m_files.size());
  m_files.push_back(path);

  std::string line;
  Where where{file, 0, 0};
  while (std::getline(in, line)) {
    ++where.line;
    where.order = ++m_order;
    std::string_view text = trim(line);  // also drops the '\r' of Windows line ends
    if (where.line == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text = trim(text.substr(3));  // UTF-8 BOM
    if (text.empty() || text.substr(0, 2) == "**") continue;
    if (text[0] == '*') {
      keyword_line(text.substr(1), where, depth);
    } else {
      data_line(text, where);
    }
  }
  if (in.bad()) fail(Where{file, 0, 0}, "read error");
}

void InpReader::keyword_line(std::string_view text, const Where& where, int depth) {
  finish_element();
  const Keyword kw = parse_keyword(text);

  // *INCLUDE is textual: the included lines continue the current block.
  if (kw.name == "INCLUDE") {
    const std::string* input = kw.find("INPUT");
    if (!input || input->empty()) fail(where, "*INCLUDE needs INPUT=");
    if (depth >= max_include_depth) fail(where, "*INCLUDE nested too deeply");
    namespace fs = std::filesystem;
    fs::path target(*input);
    if (target.is_relative()) {
      // beside the including file; fall back to the working directory
      std::error_code ec;
      const fs::path beside = fs::path(m_files[where.file]).parent_path() / target;
      if (fs::exists(beside, ec) || !fs::exists(target, ec)) target = beside;
    }
    read_file(target.string(), depth + 1, &where);
    return;
  }

  m_block = Block::other;
  m_set.clear();
  m_entries = nullptr;
  m_generate = false;
  m_skipped_continues = false;

  if (kw.name == "NODE") {
    if (kw.find("INPUT")) fail(where, "*NODE, INPUT= is not supported, use *INCLUDE");
    const std::string* system = kw.find("SYSTEM");
    if (system && upper(*system) != "R") fail(where, "*NODE, SYSTEM=" + *system + " is not supported");
    m_block = Block::node;
    if (const std::string* nset = kw.find("NSET")) {
      if (nset->empty()) fail(where, "empty NSET= name");
      m_set = upper(*nset);
      m_entries = &m_nsets[m_set];
    }
  } else if (kw.name == "ELEMENT") {
    if (kw.find("INPUT")) fail(where, "*ELEMENT, INPUT= is not supported, use *INCLUDE");
    const std::string* type_value = kw.find("TYPE");
    if (!type_value || type_value->empty()) fail(where, "*ELEMENT needs TYPE=");
    const std::string type = upper(*type_value);
    const std::string* elset = kw.find("ELSET");
    if (elset && elset->empty()) fail(where, "empty ELSET= name");
    if (type == "C3D20" || type == "C3D20R") {
      m_block = Block::element;
      if (elset) {
        m_set = upper(*elset);
        m_entries = &m_elsets[m_set];
      }
    } else if (is_lower_dimensional(type)) {
      m_block = Block::skipped_element;
      if (elset) m_skipped_elsets.insert(upper(*elset));
    } else {
      fail(where, "element type " + type + " is not supported (need C3D20 or C3D20R)");
    }
  } else if (kw.name == "NSET" || kw.name == "ELSET") {
    const bool nset = kw.name == "NSET";
    const std::string* name = kw.find(nset ? "NSET" : "ELSET");
    if (!name || name->empty()) fail(where, nset ? "*NSET needs NSET=" : "*ELSET needs ELSET=");
    if (nset && kw.find("ELSET")) fail(where, "*NSET, ELSET= is not supported");
    m_block = nset ? Block::nset : Block::elset;
    m_generate = kw.find("GENERATE") != nullptr;
    m_set = upper(*name);
    m_entries = &(nset ? m_nsets : m_elsets)[m_set];  // declared even if it stays empty
  }
}

void InpReader::data_line(std::string_view text, const Where& where) {
  if (m_block == Block::none || m_block == Block::other) return;
  split_commas(text, m_tokens);
  // a trailing comma continues the data on the next line
  const bool continued = m_tokens.size() > 1 && m_tokens.back().empty();
  if (continued) m_tokens.pop_back();
  switch (m_block) {
    case Block::node: node_line(where); break;
    case Block::element: element_line(continued, where); break;
    case Block::skipped_element: skipped_element_line(continued, where); break;
    case Block::nset:
    case Block::elset: set_line(where); break;
    default: break;
  }
}

void InpReader::node_line(const Where& where) {
  const long id = to_id(m_tokens[0], where, "node");
  if (m_tokens.size() < 4 || m_tokens.size() > 7) {
    const std::string name = "node " + std::to_string(id);
    if (m_tokens.size() == 3) fail(where, name + " has no z coordinate, a 3D mesh is needed");
    if (m_tokens.size() < 3) fail(where, name + " needs x, y, z coordinates");
    fail(where, name + " has " + std::to_string(m_tokens.size()) + " entries, expected id, x, y, z");
  }
  const double x = to_double(m_tokens[1], where);
  const double y = to_double(m_tokens[2], where);
  const double z = to_double(m_tokens[3], where);
  if (!m_node_index.emplace(id, static_cast<int>(m_node_ids.size())).second)
    fail(where, "duplicate node id " + std::to_string(id));
  m_node_ids.push_back(id);
  m_coords.insert(m_coords.end(), {x, y, z});
  if (m_entries) m_entries->push_back(SetEntry{id, id, 1, false, where});
}

void InpReader::element_line(bool continued, const Where& where) {
  if (m_pending.empty()) {
    m_pending_where = where;
    m_pending.push_back(to_id(m_tokens[0], where, "element"));
  } else {
    m_pending.push_back(to_long(m_tokens[0], where));
  }
  for (std::size_t i = 1; i < m_tokens.size(); ++i) {
    if (m_pending.size() == element_entries) {
      m_pending.resize(element_entries + m_tokens.size() - i);  // for the count in the message
      fail(m_pending_where, element_count_error());
    }
    m_pending.push_back(to_long(m_tokens[i], where));
  }
  if (m_pending.size() == element_entries) {
    store_element();
  } else if (!continued && m_tokens.size() != max_entries_per_line) {
    fail(m_pending_where, element_count_error());
  }
}

void InpReader::skipped_element_line(bool continued, const Where& where) {
  // Only the ids are kept, so that *ELSET may name these elements.
  if (!m_skipped_continues) m_skipped_ids.push_back(to_id(m_tokens[0], where, "element"));
  m_skipped_continues = continued;
}

void InpReader::store_element() {
  const long id = m_pending[0];
  if (!m_element_index.emplace(id, static_cast<int>(m_element_ids.size())).second)
    fail(m_pending_where, "duplicate element id " + std::to_string(id));
  m_element_ids.push_back(id);
  m_element_nodes.insert(m_element_nodes.end(), m_pending.begin() + 1, m_pending.end());
  m_element_where.push_back(m_pending_where);
  if (m_entries) m_entries->push_back(SetEntry{id, id, 1, false, m_pending_where});
  m_pending.clear();
}

void InpReader::finish_element() {
  if (!m_pending.empty()) fail(m_pending_where, element_count_error());
}

void InpReader::set_line(const Where& where) {
  const bool nset = m_block == Block::nset;
  if (m_generate) {
    std::vector<std::string_view> values;
    for (std::string_view t : m_tokens)
      if (!t.empty()) values.push_back(t);
    if (values.size() < 2 || values.size() > 3) fail(where, "GENERATE needs first, last[, step]");
    SetEntry range{to_long(values[0], where), to_long(values[1], where), 1, true, where};
    if (values.size() == 3) range.step = to_long(values[2], where);
    if (range.step <= 0) fail(where, "GENERATE step must be positive");
    if (range.first <= 0 || range.last < range.first)
      fail(where, "bad GENERATE range " + std::to_string(range.first) + ", " + std::to_string(range.last));
    m_entries->push_back(range);
    m_checks.push_back(RefCheck{nset, range});
    return;
  }
  for (std::string_view token : m_tokens) {
    if (token.empty()) continue;
    if (looks_numeric(token)) {
      const long id = to_long(token, where);
      const SetEntry entry{id, id, 1, false, where};
      m_entries->push_back(entry);
      m_checks.push_back(RefCheck{nset, entry});
      continue;
    }
    // the name of a set defined before: its members so far
    const std::string name = upper(token);
    auto& sets = nset ? m_nsets : m_elsets;
    const auto it = sets.find(name);
    if (it != sets.end()) {
      if (&it->second != m_entries) m_entries->insert(m_entries->end(), it->second.begin(), it->second.end());
    } else if (nset || !m_skipped_elsets.count(name)) {
      fail(where, (nset ? "unknown node set " : "unknown element set ") + quote_token(name) +
                      (nset ? " in *NSET" : " in *ELSET"));
    }
  }
}

Mesh InpReader::build() {
  if (m_element_ids.empty())
    throw InputError(m_files[0], 0,
                     m_node_ids.empty() ? "no *NODE and no C3D20 *ELEMENT: not an Abaqus/CalculiX .inp deck"
                                        : "no C3D20 elements in the file");

  Mesh mesh;
  const int num_nodes = static_cast<int>(m_node_ids.size());
  const int num_elements = static_cast<int>(m_element_ids.size());
  mesh.nodes.resize(num_nodes, 3);
  std::copy(m_coords.begin(), m_coords.end(), mesh.nodes.data());

  // Of the problems found only now, report the first in the deck.
  std::optional<std::pair<Where, std::string>> error;
  auto report = [&](const Where& where, std::string what) {
    if (!error || where.order < error->first.order) error.emplace(where, std::move(what));
  };

  mesh.elements.resize(num_elements, hex20::num_nodes);
  for (int e = 0; e < num_elements && !error; ++e) {
    for (int i = 0; i < hex20::num_nodes; ++i) {
      const long node = m_element_nodes[static_cast<std::size_t>(e) * hex20::num_nodes + i];
      const auto it = m_node_index.find(node);
      if (it == m_node_index.end()) {
        report(m_element_where[e], "element " + std::to_string(m_element_ids[e]) + " refers to unknown node " +
                                       std::to_string(node));
        break;
      }
      mesh.elements(e, i) = it->second;
    }
  }

  const SortedIds nodes_sorted = sorted_ids(m_node_ids);
  const SortedIds elements_sorted = sorted_ids(m_element_ids);
  const SortedIds skipped_sorted = sorted_ids(m_skipped_ids);
  auto is_skipped = [&](long id) { return any_in_range(skipped_sorted, SetEntry{id, id, 1, true, {}}); };

  for (const RefCheck& check : m_checks) {
    const SetEntry& e = check.entry;
    if (error && error->first.order < e.where.order) break;
    if (check.node && !e.generated && !m_node_index.count(e.first)) {
      report(e.where, "*NSET refers to unknown node " + std::to_string(e.first));
    } else if (check.node && e.generated && !any_in_range(nodes_sorted, e)) {
      report(e.where, "*NSET GENERATE range " + std::to_string(e.first) + ", " + std::to_string(e.last) +
                          " matches no node");
    } else if (!check.node && !e.generated && !m_element_index.count(e.first) && !is_skipped(e.first)) {
      report(e.where, "*ELSET refers to unknown element " + std::to_string(e.first));
    } else if (!check.node && e.generated && !any_in_range(elements_sorted, e) && !any_in_range(skipped_sorted, e)) {
      report(e.where, "*ELSET GENERATE range " + std::to_string(e.first) + ", " + std::to_string(e.last) +
                          " matches no element");
    }
  }
  if (error) fail(error->first, error->second);

  // Nodes no C3D20 element uses (a mesher's geometry points, the nodes of
  // skipped shells) would carry neither mass nor stiffness: the system would
  // be singular. They are dropped, from the node sets too.
  std::vector<int> kept_index(num_nodes, -1);
  for (int i = 0; i < mesh.elements.size(); ++i) kept_index[mesh.elements.data()[i]] = 0;
  int num_kept = 0;
  for (int n = 0; n < num_nodes; ++n) {
    if (kept_index[n] < 0) {
      mesh.unused_node_ids.push_back(m_node_ids[n]);
      continue;
    }
    kept_index[n] = num_kept;
    mesh.nodes.row(num_kept) = mesh.nodes.row(n);
    m_node_ids[num_kept] = m_node_ids[n];
    ++num_kept;
  }
  if (num_kept < num_nodes) {
    mesh.nodes.conservativeResize(num_kept, 3);
    m_node_ids.resize(num_kept);
    for (int i = 0; i < mesh.elements.size(); ++i) mesh.elements.data()[i] = kept_index[mesh.elements.data()[i]];
  }

  for (const auto& [name, entries] : m_nsets) {
    std::vector<int> indices;
    auto add = [&](int old_index) {
      if (kept_index[old_index] >= 0) indices.push_back(kept_index[old_index]);
    };
    for (const SetEntry& e : entries) {
      if (e.generated) {
        for_each_in_range(nodes_sorted, e, add);
      } else {
        add(m_node_index.at(e.first));
      }
    }
    mesh.node_sets[name] = sorted_unique(std::move(indices));
  }
  for (const auto& [name, entries] : m_elsets) {
    std::vector<int> indices;
    for (const SetEntry& e : entries) {
      if (e.generated) {
        for_each_in_range(elements_sorted, e, [&](int i) { indices.push_back(i); });
      } else if (const auto it = m_element_index.find(e.first); it != m_element_index.end()) {
        indices.push_back(it->second);  // else a skipped lower-dimensional element
      }
    }
    mesh.element_sets[name] = sorted_unique(std::move(indices));
  }

  mesh.node_ids = std::move(m_node_ids);
  mesh.element_ids = std::move(m_element_ids);
  return mesh;
}

long InpReader::to_long(std::string_view token, const Where& where) const {
  char buffer[32];
  if (token.empty() || token.size() >= sizeof buffer) fail(where, "not an integer: " + quote_token(token));
  std::memcpy(buffer, token.data(), token.size());
  buffer[token.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(buffer, &end, 10);
  if (end != buffer + token.size() || is_space(buffer[0])) fail(where, "not an integer: " + quote_token(token));
  if (errno == ERANGE) fail(where, "integer out of range: " + quote_token(token));
  return value;
}

long InpReader::to_id(std::string_view token, const Where& where, const char* what) const {
  const long id = to_long(token, where);
  if (id <= 0) fail(where, std::string(what) + " id must be positive: " + quote_token(token));
  return id;
}

double InpReader::to_double(std::string_view token, const Where& where) const {
  char buffer[64];
  if (token.empty() || token.size() >= sizeof buffer) fail(where, "not a number: " + quote_token(token));
  for (std::size_t i = 0; i < token.size(); ++i) {
    const char c = token[i];
    buffer[i] = (c == 'D' || c == 'd') ? 'E' : c;  // Fortran exponent 1.0D+02
  }
  buffer[token.size()] = '\0';
  char* end = nullptr;
  const double value = std::strtod(buffer, &end);
  if (end != buffer + token.size() || is_space(buffer[0])) fail(where, "not a number: " + quote_token(token));
  if (!std::isfinite(value)) fail(where, "not a finite number: " + quote_token(token));
  return value;
}

}  // namespace

Mesh read_inp(const std::string& path) { return InpReader().read(path); }

}  // namespace myofem::fem
