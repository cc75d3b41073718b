#pragma once
/// @file cage_lattice.hpp
/// The cage as a lattice in tube coordinates: 2C + 1 levels along the
/// centreline (the bricks' end faces at the even ones, their longitudinal
/// mid-edge nodes at the odd ones), each a fitted section of A x B
/// quadrilaterals; and the C3D20 mesh it makes. Every node lies on the
/// sweep, X = C(s) + a N1(s) + b N2(s), mid-edge nodes included, so the
/// bricks curve with a bent, twisted or tapered muscle.
///
/// Natural directions: xi along a (the sections' first, widest axis), eta
/// along b, zeta along the centreline; fibers along zeta run along the cage.

#include <string>
#include <vector>

#include "cage/section_fit.hpp"
#include "cage/sweep_frame.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

/// Node set names of the cage's two end faces: ORIGIN at the end the
/// centreline runs toward (its largest world component growing, see
/// principal_axes.hpp), INSERTION at the other.
inline const std::string origin_set = "ORIGIN";
inline const std::string insertion_set = "INSERTION";
/// Every node, and every element.
inline const std::string all_nodes_set = "ALL";
inline const std::string muscle_set = "MUSCLE";

struct CageLattice {
  int num_a = 1, num_b = 1, num_c = 1;  ///< bricks across (a, b) and along
  std::vector<double> level_s;          ///< 2 num_c + 1 arc lengths, increasing, cm
  std::vector<SectionLattice> levels;   ///< 2 num_c + 1 sections (at odd levels only the corners are used)
};

/// The C3D20 mesh of the lattice: node ids from 1 level by level (b, then a,
/// fastest), element ids from 1 along the centreline (then b, then a
/// fastest); node sets ORIGIN, INSERTION and ALL, element set MUSCLE.
fem::Mesh cage_mesh(const CageLattice& lattice, const SweepFrame& frame);

/// Natural coordinates' lattice index: for element (ia, kb, jc) and a node
/// of natural coordinates (xi, eta, zeta) in {-1, 0, 1}, the lattice
/// position (2 ia + 1 + xi, 2 kb + 1 + eta, 2 jc + 1 + zeta).
struct LatticeIndex {
  int i, k, j;
};
LatticeIndex lattice_index(int ia, int kb, int jc, int node);

}  // namespace myofem::cage
