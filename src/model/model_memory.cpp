#include "model/model_memory.hpp"

#include <cmath>
#include <string>

#include "util/errors.hpp"
#include "util/machine_memory.hpp"

namespace myofem::model {

ModelMemory model_memory(int num_nodes, int num_elements) {
  ModelMemory memory;
  const double nodes = num_nodes, elements = num_elements, dofs = 3.0 * nodes;
  memory.shapes = elements * 27.0 * (20.0 + 60.0 + 1.0) * 8.0;
  memory.matrices = 9.0 * 20.0 * nodes * (3.0 * 8.0 + 4.0);
  memory.factorization = 0.5 * 13.0 * std::pow(dofs, 4.0 / 3.0) * (8.0 + 4.0);
  return memory;
}

void require_memory(const scene::Scene& scene) {
  const ModelMemory need = model_memory(scene.mesh.num_nodes(), scene.mesh.num_elements());
  const double usable = static_cast<double>(usable_memory_bytes());
  if (need.total() <= usable) return;
  throw InputError(scene.file, 0,
                   "the model needs at least " + format_bytes(need.total()) + " (" +
                       std::to_string(scene.mesh.num_nodes()) + " nodes, " + std::to_string(scene.mesh.num_elements()) +
                       " elements: shape data " + format_bytes(need.shapes) + ", matrices " +
                       format_bytes(need.matrices) + ", their factorisation about " + format_bytes(need.factorization) +
                       "); this machine allows " + format_bytes(usable) + ": use a coarser mesh");
}

}  // namespace myofem::model
