// libFuzzer: the .inp reader (fem::read_inp). A result must be a consistent
// mesh: every element's nodes and every set's members in range, ids one per
// row, sets sorted and unique.

#include <algorithm>
#include <cstdint>

#include "fem/inp_reader.hpp"
#include "fuzz_input.hpp"

using namespace myofem;

namespace {

bool sorted_unique_below(const std::vector<int>& members, int bound) {
  return std::is_sorted(members.begin(), members.end()) &&
         std::adjacent_find(members.begin(), members.end()) == members.end() &&
         (members.empty() || (members.front() >= 0 && members.back() < bound));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input("deck.inp", data, size);
  fuzz::expect_result_or_input_error([&] {
    const fem::Mesh mesh = fem::read_inp(path);
    fuzz::require(static_cast<int>(mesh.node_ids.size()) == mesh.num_nodes(), "one id per node");
    fuzz::require(static_cast<int>(mesh.element_ids.size()) == mesh.num_elements(), "one id per element");
    fuzz::require(mesh.num_elements() > 0, "a mesh has elements");
    for (int e = 0; e < mesh.num_elements(); ++e)
      for (int a = 0; a < mesh.elements.cols(); ++a)
        fuzz::require(mesh.elements(e, a) >= 0 && mesh.elements(e, a) < mesh.num_nodes(), "element nodes in range");
    fuzz::require(mesh.nodes.allFinite(), "finite coordinates");
    for (const auto& [name, members] : mesh.node_sets) fuzz::require(sorted_unique_below(members, mesh.num_nodes()), "node set");
    for (const auto& [name, members] : mesh.element_sets)
      fuzz::require(sorted_unique_below(members, mesh.num_elements()), "element set");
  });
  return 0;
}
