#include "cage/deck_writer.hpp"

#include <cstdlib>
#include <limits>

#include "util/number_format.hpp"

namespace myofem::cage {

namespace {

constexpr int ids_per_line = 10;       // set members per data line (Abaqus allows 16)
constexpr int first_line_nodes = 15;   // an element's first line: its id and 15 nodes

void write_ids(const std::vector<long>& ids, std::ostream& out) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out << ids[i];
    out << ((i + 1) % ids_per_line == 0 || i + 1 == ids.size() ? "\n" : ", ");
  }
}

constexpr std::size_t max_number_width = 20;  // what ccx reads of a number

}  // namespace

std::string deck_text(double value) {
  std::string longest_fitting;
  for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    const std::string text = format_number(value, digits);
    if (std::strtod(text.c_str(), nullptr) == value && text.size() <= max_number_width) return text;
    if (text.size() <= max_number_width) longest_fitting = text;
  }
  return longest_fitting;
}

double deck_number(double value) { return std::strtod(deck_text(value).c_str(), nullptr); }

void round_to_deck(fem::Mesh& mesh) {
  for (Eigen::Index i = 0; i < mesh.nodes.size(); ++i) mesh.nodes.data()[i] = deck_number(mesh.nodes.data()[i]);
}

void write_deck(const fem::Mesh& mesh, const std::vector<std::string>& comments, const std::string& element_set,
                std::ostream& out) {
  for (const std::string& line : comments) out << "** " << line << "\n";
  out << "*NODE\n";
  for (int n = 0; n < mesh.num_nodes(); ++n)
    out << mesh.node_ids[n] << ", " << deck_text(mesh.nodes(n, 0)) << ", " << deck_text(mesh.nodes(n, 1)) << ", "
        << deck_text(mesh.nodes(n, 2)) << "\n";
  out << "*ELEMENT, TYPE=C3D20, ELSET=" << element_set << "\n";
  for (int e = 0; e < mesh.num_elements(); ++e) {
    out << mesh.element_ids[e];
    for (int k = 0; k < fem::hex20::num_nodes; ++k)
      out << (k == first_line_nodes ? ",\n" : ", ") << mesh.node_ids[mesh.elements(e, k)];
    out << "\n";
  }
  for (const auto& [name, members] : mesh.element_sets) {
    if (name == element_set) continue;
    std::vector<long> ids;
    for (int e : members) ids.push_back(mesh.element_ids[e]);
    out << "*ELSET, ELSET=" << name << "\n";
    write_ids(ids, out);
  }
  for (const auto& [name, members] : mesh.node_sets) {
    std::vector<long> ids;
    for (int n : members) ids.push_back(mesh.node_ids[n]);
    out << "*NSET, NSET=" << name << "\n";
    write_ids(ids, out);
  }
}

}  // namespace myofem::cage
