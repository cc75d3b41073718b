#pragma once
/// @file model_memory.hpp
/// What a full model of a mesh needs in memory, estimated from its size
/// before anything is allocated, so that a scene asking for more than the
/// machine has is refused with the numbers (exit 2) instead of dying in an
/// allocation or under the out-of-memory killer. A lower estimate: it never
/// refuses a model that fits.

#include "scene/scene.hpp"

namespace myofem::model {

struct ModelMemory {
  double shapes = 0.0;         ///< bytes: shape data at every integration point
  double matrices = 0.0;       ///< bytes: K, M, C in one pattern (values and indices)
  double factorization = 0.0;  ///< bytes: a sparse Cholesky factor of n = 3 #nodes
  double total() const { return shapes + matrices + factorization; }
};

/// - shapes: 27 points x (20 values + 60 gradients + 1 weight) doubles per element;
/// - matrices: at least 9 x 20 nonzeros per node (its own element's 20
///   nodes), three value arrays and one index array;
/// - factorization: half of 13 n^(4/3) entries (8-byte values and 4-byte
///   rows); 13 n^(4/3) is the nested dissection's fill measured on these
///   meshes (1.0e6 at n = 4,515, 1.7e7 at 30,051).
ModelMemory model_memory(int num_nodes, int num_elements);

/// Throws InputError on the scene when its full model needs more than
/// usable_memory_bytes().
void require_memory(const scene::Scene& scene);

}  // namespace myofem::model
