#include "cage/cage_locator.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace myofem::cage {

namespace {

constexpr int max_walk_steps = 6;

/// (xi, eta) of point p in the bilinear quadrilateral c00 c10 c11 c01, by a
/// few Newton steps; true when they settle inside (with slack).
bool bilinear_inverse(const Eigen::Vector2d& p, const Eigen::Vector2d& c00, const Eigen::Vector2d& c10,
                      const Eigen::Vector2d& c11, const Eigen::Vector2d& c01, Eigen::Vector2d& xi) {
  xi.setZero();
  for (int it = 0; it < 8; ++it) {
    const double x = xi[0], y = xi[1];
    const Eigen::Vector2d f = 0.25 * ((1 - x) * (1 - y) * c00 + (1 + x) * (1 - y) * c10 + (1 + x) * (1 + y) * c11 +
                                      (1 - x) * (1 + y) * c01) - p;
    Eigen::Matrix2d j;
    j.col(0) = 0.25 * (-(1 - y) * c00 + (1 - y) * c10 + (1 + y) * c11 - (1 + y) * c01);
    j.col(1) = 0.25 * (-(1 - x) * c00 - (1 + x) * c10 + (1 + x) * c11 + (1 - x) * c01);
    const double det = j.determinant();
    if (!(std::abs(det) > 0.0)) return false;
    xi -= j.inverse() * f;
  }
  return xi.cwiseAbs().maxCoeff() <= 1.0 + 1e-6;
}

}  // namespace

CageLocator::CageLocator(const fem::Mesh& mesh, const CageLattice& lattice) : m_mesh(mesh), m_lattice(lattice) {}
CageLocator::~CageLocator() = default;

int CageLocator::element_index(int ia, int kb, int jc) const {
  return ia + m_lattice.num_a * (kb + m_lattice.num_b * jc);
}

CageLocator::Location CageLocator::locate(const Eigen::Vector3d& point, const Eigen::Vector3d& tube) const {
  const int num_levels = static_cast<int>(m_lattice.level_s.size());
  const double lo = m_lattice.level_s.front(), hi = m_lattice.level_s.back();
  const double spacing = (hi - lo) / (num_levels - 1);

  // the column from s, the brick across from the nearest level's section
  const double along = (tube[0] - lo) / (2.0 * spacing);
  int jc = std::clamp(static_cast<int>(std::floor(along)), 0, m_lattice.num_c - 1);
  const int level = std::clamp(static_cast<int>(std::lround((tube[0] - lo) / spacing)), 0, num_levels - 1);
  const SectionLattice& section = m_lattice.levels[level];
  const Eigen::Vector2d ab = tube.tail<2>();
  int ia = 0, kb = 0;
  Eigen::Vector2d start2(0.0, 0.0);
  double nearest = INFINITY;
  for (int k = 0; k < m_lattice.num_b; ++k)
    for (int i = 0; i < m_lattice.num_a; ++i) {
      const Eigen::Vector2d &c00 = section.at(2 * i, 2 * k), &c10 = section.at(2 * i + 2, 2 * k);
      const Eigen::Vector2d &c11 = section.at(2 * i + 2, 2 * k + 2), &c01 = section.at(2 * i, 2 * k + 2);
      Eigen::Vector2d xi;
      if (bilinear_inverse(ab, c00, c10, c11, c01, xi)) {
        ia = i;
        kb = k;
        start2 = xi.cwiseMax(-1.0).cwiseMin(1.0);
        nearest = -1.0;
        break;
      }
      const double d = (0.25 * (c00 + c10 + c11 + c01) - ab).squaredNorm();
      if (d < nearest) {
        nearest = d;
        ia = i;
        kb = k;
      }
    }
  Eigen::Vector3d xi(start2[0], start2[1], std::clamp(2.0 * (along - jc) - 1.0, -1.0, 1.0));

  // Newton in the guessed brick; walk across the faces it points beyond
  for (int step = 0; step < max_walk_steps; ++step) {
    const int e = element_index(ia, kb, jc);
    const fem::hex20::NodeCoords coords = m_mesh.element_coords(e);
    const embed::NaturalPoint natural = embed::invert_isoparametric_map(coords, point, xi, 1e-10, 30);
    if (!natural.converged) break;
    if (embed::in_reference_cube(natural.xi)) return {true, 0.0, e, natural.xi};
    int axis = 0;
    natural.xi.cwiseAbs().maxCoeff(&axis);
    const int direction = natural.xi[axis] > 0.0 ? 1 : -1;
    int next[3] = {ia, kb, jc};
    next[axis] += direction;
    const int limit[3] = {m_lattice.num_a, m_lattice.num_b, m_lattice.num_c};
    if (next[axis] < 0 || next[axis] >= limit[axis]) {
      // beyond the cage's boundary here: outside, by the distance to this brick
      const embed::ClosestPoint closest =
          embed::closest_point_in_element(coords, point, natural.xi.cwiseMax(-1.0).cwiseMin(1.0));
      return {false, closest.distance, e, closest.xi};
    }
    ia = next[0];
    kb = next[1];
    jc = next[2];
    xi = natural.xi;
    xi[axis] -= 2.0 * direction;  // the same point in the neighbour's coordinates, roughly
    xi = xi.cwiseMax(-1.0).cwiseMin(1.0);
  }

  // the walk did not settle: the general search
  if (!m_general) m_general = std::make_unique<embed::PointLocator>(m_mesh);
  const embed::MeshLocation at = m_general->locate(point, 0.0);
  return {at.inside, at.inside ? 0.0 : at.distance, at.element, at.xi};
}

}  // namespace myofem::cage
