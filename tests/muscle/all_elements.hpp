#pragma once
/// @file all_elements.hpp
/// Every element index of a mesh, for fibers over the whole muscle.

#include <numeric>
#include <vector>

#include "fem/mesh.hpp"

namespace myofem::testing {

inline std::vector<int> all_elements(const fem::Mesh& mesh) {
  std::vector<int> all(static_cast<std::size_t>(mesh.num_elements()));
  std::iota(all.begin(), all.end(), 0);
  return all;
}

}  // namespace myofem::testing
