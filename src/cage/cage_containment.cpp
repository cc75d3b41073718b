#include "cage/cage_containment.hpp"

#include "cage/cage_locator.hpp"
#include "cage/lattice_push.hpp"
#include "util/profiler.hpp"

namespace myofem::cage {

Containment hold_points(CageLattice& lattice, const SweepFrame& frame, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<Eigen::Vector3d>& tube, int max_pushes) {
  MYOFEM_PROFILE_SCOPE("cage.containment");
  Containment out;
  std::vector<std::size_t> to_check(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) to_check[p] = p;
  for (int round = 0;; ++round) {
    out.mesh = cage_mesh(lattice, frame);
    const CageLocator locator(out.mesh, lattice);
    std::vector<OutsidePoint> outside;
    std::vector<std::size_t> outside_index;
    for (std::size_t p : to_check) {
      const CageLocator::Location at = locator.locate(points[p], tube[p]);
      if (!at.inside) {
        outside.push_back({at.element, at.xi, at.distance});
        outside_index.push_back(p);
      }
    }
    if (outside.empty()) {
      if (to_check.size() == points.size()) return out;
      // the pushes only let the outline out, but check every point once more
      to_check.resize(points.size());
      for (std::size_t p = 0; p < points.size(); ++p) to_check[p] = p;
      continue;
    }
    if (out.num_pushes >= max_pushes) {
      out.num_outside = static_cast<int>(outside.size());
      return out;
    }
    ++out.num_pushes;
    push_lattice_out(lattice, outside);
    to_check = outside_index;
  }
}

}  // namespace myofem::cage
