#include "solve/rigid_motions.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>

namespace myofem::solve {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Below this, a singular value of the orthonormal basis' rotation half is
/// round-off: the motions are translations.
constexpr double rank_tolerance = 1e-6;

struct PartFrame {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double length = 1.0;
  int num_nodes = 0;
};

std::vector<PartFrame> part_frames(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
                                   const std::vector<int>& part_of_node, int num_parts) {
  std::vector<PartFrame> frames(static_cast<std::size_t>(num_parts));
  for (Eigen::Index n = 0; n < nodes.rows(); ++n) {
    const int part = part_of_node[static_cast<std::size_t>(n)];
    if (part < 0) continue;
    frames[static_cast<std::size_t>(part)].centroid += nodes.row(n).transpose();
    ++frames[static_cast<std::size_t>(part)].num_nodes;
  }
  std::vector<double> square_sum(frames.size(), 0.0);
  for (auto& frame : frames)
    if (frame.num_nodes > 0) frame.centroid /= frame.num_nodes;
  for (Eigen::Index n = 0; n < nodes.rows(); ++n) {
    const int part = part_of_node[static_cast<std::size_t>(n)];
    if (part < 0) continue;
    square_sum[static_cast<std::size_t>(part)] +=
        (nodes.row(n).transpose() - frames[static_cast<std::size_t>(part)].centroid).squaredNorm();
  }
  for (std::size_t p = 0; p < frames.size(); ++p) {
    const double rms = frames[p].num_nodes > 0 ? std::sqrt(square_sum[p] / frames[p].num_nodes) : 0.0;
    // a part of coincident nodes has no size: any length gives the same null space
    frames[p].length = rms > 0.0 ? rms : 1.0;
  }
  return frames;
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", std::abs(value) < 1e-12 ? 0.0 : value);
  return text;
}

std::string format_point(const Eigen::Vector3d& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) + ")";
}

/// "x", "y" or "z" for a world axis (either sense), else the vector.
std::string direction_name(Eigen::Vector3d v) {
  v.normalize();
  static const char* const axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) > 1.0 - 1e-9) return axes[k];
  // one sense of the line: its first non-zero component positive
  for (int k = 0; k < 3; ++k)
    if (std::abs(v[k]) > 1e-12) {
      if (v[k] < 0.0) v = -v;
      break;
    }
  return format_point(v);
}

/// Words for a subspace of directions, given by orthonormal columns:
/// "x, y, z", "x, y" (a plane normal to an axis), "x", or the vectors.
std::string subspace_name(const Eigen::Matrix3Xd& directions) {
  if (directions.cols() == 3) return "x, y, z";
  if (directions.cols() == 1) return direction_name(directions.col(0));
  const Eigen::Vector3d normal = directions.col(0).cross(directions.col(1)).normalized();
  static const char* const pairs[] = {"y, z", "x, z", "x, y"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(normal[k]) > 1.0 - 1e-9) return pairs[k];
  return "any direction normal to " + direction_name(normal);
}

}  // namespace

Eigen::Vector3d FreeRigidMotions::displacement(int k, const Eigen::Vector3d& x) const {
  const Vector6d q = basis.col(k);
  return q.head<3>() + q.tail<3>().cross(x - centroid) / length;
}

std::vector<FreeRigidMotions> unresisted_rigid_motions(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, int num_parts, const std::vector<PointRestraint>& restraints) {
  const std::vector<PartFrame> frames = part_frames(nodes, part_of_node, num_parts);
  std::vector<Matrix6d> gram(static_cast<std::size_t>(num_parts), Matrix6d::Zero());
  for (const PointRestraint& restraint : restraints) {
    if (restraint.part < 0 || restraint.part >= num_parts) continue;
    const double norm = restraint.direction.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) continue;
    const PartFrame& frame = frames[static_cast<std::size_t>(restraint.part)];
    const Eigen::Vector3d n = restraint.direction / norm;
    const Eigen::Vector3d r = (restraint.point - frame.centroid) / frame.length;
    Vector6d row;
    row << n, r.cross(n);
    if (!row.allFinite()) continue;
    gram[static_cast<std::size_t>(restraint.part)].selfadjointView<Eigen::Lower>().rankUpdate(row);
  }
  std::vector<FreeRigidMotions> result;
  for (int p = 0; p < num_parts; ++p) {
    const PartFrame& frame = frames[static_cast<std::size_t>(p)];
    if (frame.num_nodes == 0) continue;
    Matrix6d g = gram[static_cast<std::size_t>(p)].selfadjointView<Eigen::Lower>();
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(g);
    const Vector6d values = eigen.eigenvalues();  // ascending
    const double largest = values[5];
    std::vector<int> free;
    for (int k = 0; k < 6; ++k)
      if (!(largest > 0.0) || values[k] <= free_motion_tolerance * largest) free.push_back(k);
    if (free.empty()) continue;
    FreeRigidMotions motions;
    motions.part = p;
    motions.centroid = frame.centroid;
    motions.length = frame.length;
    motions.basis.resize(6, static_cast<Eigen::Index>(free.size()));
    for (std::size_t j = 0; j < free.size(); ++j)
      motions.basis.col(static_cast<Eigen::Index>(j)) =
          largest > 0.0 ? Vector6d(eigen.eigenvectors().col(free[j])) : Vector6d(Vector6d::Unit(free[j]));
    result.push_back(std::move(motions));
  }
  return result;
}

double push_along_free_motions(
    const FreeRigidMotions& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const Eigen::VectorXd& forces) {
  Vector6d resultant = Vector6d::Zero();
  double scale = 0.0;
  for (Eigen::Index n = 0; n < nodes.rows(); ++n) {
    if (part_of_node[static_cast<std::size_t>(n)] != free.part) continue;
    const Eigen::Vector3d f = forces.segment<3>(3 * n);
    const Eigen::Vector3d r = (nodes.row(n).transpose() - free.centroid) / free.length;
    resultant.head<3>() += f;
    resultant.tail<3>() += r.cross(f);
    scale += f.norm() * (1.0 + r.norm());
  }
  return scale > 0.0 ? (free.basis.transpose() * resultant).norm() / scale : 0.0;
}

namespace {

/// Row k: motion k's displacement at every free DOF (zero outside its part).
Eigen::MatrixXd free_dof_displacements(
    const std::vector<FreeRigidMotions>& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const std::vector<int>& free_to_full) {
  Eigen::Index num_motions = 0;
  for (const auto& motions : free) num_motions += motions.count();
  Eigen::MatrixXd displacements = Eigen::MatrixXd::Zero(num_motions, static_cast<Eigen::Index>(free_to_full.size()));
  Eigen::Index row = 0;
  for (const auto& motions : free)
    for (int k = 0; k < motions.count(); ++k, ++row)
      for (std::size_t i = 0; i < free_to_full.size(); ++i) {
        const int node = free_to_full[i] / 3;
        if (part_of_node[static_cast<std::size_t>(node)] != motions.part) continue;
        displacements(row, static_cast<Eigen::Index>(i)) =
            motions.displacement(k, nodes.row(node).transpose())[free_to_full[i] % 3];
      }
  return displacements;
}

}  // namespace

Eigen::VectorXd without_free_motions(
    const std::vector<FreeRigidMotions>& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const std::vector<int>& free_to_full, const Eigen::VectorXd& displacement) {
  const Eigen::MatrixXd motions = free_dof_displacements(free, nodes, part_of_node, free_to_full);
  if (motions.rows() == 0) return displacement;
  const Eigen::VectorXd fit = (motions * motions.transpose()).ldlt().solve(motions * displacement);
  return displacement - motions.transpose() * fit;
}

std::vector<int> dofs_holding(
    const std::vector<FreeRigidMotions>& free,
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& nodes,
    const std::vector<int>& part_of_node, const std::vector<int>& free_to_full) {
  const Eigen::MatrixXd displacements = free_dof_displacements(free, nodes, part_of_node, free_to_full);
  const Eigen::Index num_motions = displacements.rows();
  if (num_motions == 0) return {};
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(displacements);
  std::vector<int> held;
  for (Eigen::Index k = 0; k < num_motions; ++k) held.push_back(static_cast<int>(qr.colsPermutation().indices()(k)));
  return held;
}

std::string describe_rigid_motions(const FreeRigidMotions& free) {
  const Eigen::Index count = free.basis.cols();
  if (count == 0) return "";
  // rotation axes: the range of the basis' rotation half; translations:
  // the combinations with no rotation (its null space)
  const Eigen::Matrix3Xd rotation_half = free.basis.bottomRows<3>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rotation_half, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sigma = svd.singularValues();
  int num_rotations = 0;
  while (num_rotations < sigma.size() && sigma[num_rotations] > rank_tolerance) ++num_rotations;
  const Eigen::MatrixXd& v = svd.matrixV();
  const Eigen::Matrix3Xd translations =
      free.basis.topRows<3>() * v.rightCols(count - num_rotations);
  const Eigen::Matrix3Xd axes = svd.matrixU().leftCols(num_rotations);

  std::string text;
  if (translations.cols() > 0) text = "translation along " + subspace_name(translations);
  if (num_rotations == 0) return text;
  if (!text.empty()) text += " and ";
  text += "rotation about " + subspace_name(axes);

  // where the axes pass: the point p with t_i = a_i x (c - p) / L for every
  // free rotation i (t_i with the free translations taken out); none when a
  // free translation makes the place of the axis arbitrary
  if (translations.cols() > 1 || (translations.cols() == 1 && num_rotations > 1)) return text;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> rotations;
  for (int i = 0; i < num_rotations; ++i) {
    const Eigen::VectorXd z = v.col(i) / sigma[i];
    const Eigen::Vector3d axis = free.basis.bottomRows<3>() * z;
    Eigen::Vector3d t = free.basis.topRows<3>() * z;
    for (Eigen::Index j = 0; j < translations.cols(); ++j) t -= translations.col(j).dot(t) * translations.col(j);
    Eigen::Matrix3d cross;
    cross << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    normal += cross.transpose() * cross;
    rhs += cross.transpose() * t * free.length;
    rotations.emplace_back(axis, t);
  }
  // the component of c - p along a lone axis is arbitrary: the least-norm s
  const Eigen::Vector3d s = normal.completeOrthogonalDecomposition().solve(rhs);
  for (const auto& [axis, t] : rotations)
    if ((axis.cross(s) / free.length - t).norm() > rank_tolerance) return text;
  return text + " through " + format_point(free.centroid - s);
}

}  // namespace myofem::solve
