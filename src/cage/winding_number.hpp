#pragma once
/// @file winding_number.hpp
/// The generalised winding number of a triangle surface (Jacobson, Kavan and
/// Sorkine-Hornung 2013): the signed solid angle the surface subtends at a
/// point over 4 pi. It is 1 inside and 0 outside a closed, outward surface,
/// and degrades gracefully where the surface has holes, gaps, duplicated or
/// stray pieces: a point inside a surface with a small hole still sees
/// nearly the whole sphere, so w > 1/2 stays a robust inside test. (It does
/// need a consistent orientation; see consistent_orientation.hpp.)
///
/// Evaluated hierarchically (Barill, Dickson, Schmidt, Levin and Jacobson
/// 2018, "Fast winding numbers for soups and clouds"): a tree of triangle
/// clusters, each far cluster replaced by the first two terms of its
/// multipole expansion about its area centroid c (its triangles' summed
/// area vectors N, and their first moments M = sum a_t n_t (p_t - c)^T),
/// the near ones summed exactly:
///   w ~ (1 / 4 pi) [ r.N / |r|^3 + tr(M) / |r|^3 - 3 r^T M r / |r|^5 ],  r = c - q.

#include <Eigen/Core>

#include <vector>

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

/// The signed solid angle of triangle (a, b, c) seen from `point`, over 4 pi:
/// in (-1/2, 1/2), positive when the point lies behind the triangle, on the
/// side opposite its normal (b - a) x (c - a), as a point inside an outward
/// surface does (Van Oosterom and Strackee 1983:
/// tan(Omega / 2) = det[a b c] / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|),
/// a, b, c taken from the point).
/// @param[in] point, a, b, c positions, cm
double triangle_winding_number(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class WindingNumber {
 public:
  /// Builds the cluster tree over the triangles (copies what it needs).
  /// @param[in] vertices #vertices x 3, cm
  /// @param[in] triangles #triangles x 3, oriented outward
  /// @param[in] accuracy a cluster whose bounding radius is below
  ///   distance / accuracy is taken as its expansion (Barill's beta; 2 gives
  ///   errors of about 1e-3 on smooth surfaces, far below the 1/2 threshold)
  WindingNumber(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                double accuracy = 2.0);

  /// The generalised winding number at `point` (hierarchical).
  double operator()(const Eigen::Vector3d& point) const;
  /// The same summed over every triangle exactly (tests, reference).
  double exact(const Eigen::Vector3d& point) const;
  /// Whether w(point) > 1/2.
  bool inside(const Eigen::Vector3d& point) const { return (*this)(point) > 0.5; }

  int num_triangles() const { return static_cast<int>(m_corners.size()); }

 private:
  struct Corners {
    Eigen::Vector3d a, b, c;
  };
  struct Cluster {
    Eigen::Vector3d centre;        ///< area centroid, cm
    Eigen::Vector3d area_vector;   ///< sum of 1/2 (b - a) x (c - a), cm^2
    Eigen::Matrix3d moment;        ///< sum of area_vector_t (centroid_t - centre)^T, cm^3
    double radius_squared = 0.0;   ///< of the ball about centre holding every corner, cm^2
    int first = 0, count = 0;      ///< leaf: triangles [first, first + count) of m_corners
    int left = -1, right = -1;     ///< inner: children
  };
  int build(std::vector<int>& order, std::vector<Eigen::Vector3d>& centroids, int first, int count);

  std::vector<Corners> m_corners;  ///< in tree order
  std::vector<Cluster> m_clusters;
  double m_accuracy_squared;
};

}  // namespace myofem::cage
