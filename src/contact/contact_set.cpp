#include "contact/contact_set.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace myofem::contact {

namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// sum_i N_i(vertex) y_i over the vertex's host nodes (a position or a velocity).
Eigen::Vector3d interpolate(const RowMatrix& weights, int vertex, const Eigen::VectorXd& y) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (RowMatrix::InnerIterator it(weights, vertex); it; ++it) out += it.value() * y.segment<3>(3 * it.col());
  return out;
}

Eigen::Vector3d point_force(const Collider& c, const DistanceSample& s, const Eigen::Vector3d& velocity) {
  const double p = c.law(s.distance).force;
  Eigen::Vector3d f = p * s.normal;
  if (c.damping > 0.0) f -= c.damping * c.law.engagement(s.distance) * s.normal.dot(velocity) * s.normal;
  return f;
}

void point_tangents(const Collider& c, const DistanceSample& s, Eigen::Matrix3d& k, Eigen::Matrix3d& d) {
  const auto value = c.law(s.distance);
  const Eigen::Matrix3d nn = s.normal * s.normal.transpose();
  k = -value.slope * nn - value.force * s.hessian;
  d = c.damping * c.law.engagement(s.distance) * nn;
}

/// Whether every vertex of `group` is provably farther than the margin from
/// the collider (see EmbeddedPoints).
bool group_out_of_reach(const Collider& c, const EmbeddedPoints::Group& group, const Eigen::VectorXd& x) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int node : group.nodes) centre += x.segment<3>(3 * node);
  centre /= static_cast<double>(group.nodes.size());
  double radius = 0.0;
  for (int node : group.nodes) radius = std::max(radius, (x.segment<3>(3 * node) - centre).norm());
  return c.distance->evaluate(centre).distance - group.spread * radius >= c.law.margin;
}

}  // namespace

EmbeddedPoints EmbeddedPoints::from_interpolation(std::string name, Weights interpolation) {
  EmbeddedPoints out;
  out.name = std::move(name);
  out.interpolation = std::move(interpolation);
  out.interpolation.makeCompressed();
  std::map<std::vector<int>, int> index;
  for (int v = 0; v < out.interpolation.rows(); ++v) {
    std::vector<int> columns;
    double weight_sum = 0.0;
    for (Weights::InnerIterator it(out.interpolation, v); it; ++it) {
      columns.push_back(static_cast<int>(it.col()));
      weight_sum += std::abs(it.value());
    }
    if (columns.empty()) continue;  // no weights: the vertex cannot move or push
    const auto [at, added] = index.emplace(columns, static_cast<int>(out.groups.size()));
    if (added) out.groups.push_back({columns, {}, 0.0});
    Group& group = out.groups[at->second];
    group.vertices.push_back(v);
    group.spread = std::max(group.spread, weight_sum);
  }
  return out;
}

ContactSet::ContactSet(std::vector<Collider> colliders) : m_colliders(std::move(colliders)) {}

void ContactSet::add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& force) const {
  for (const Collider& c : m_colliders) {
    for (int node : c.nodes) {
      const DistanceSample s = c.distance->evaluate(x.segment<3>(3 * node));
      if (s.distance >= c.law.margin) continue;
      force.segment<3>(3 * node) += point_force(c, s, v.segment<3>(3 * node));
    }
    for (const auto& surface : c.surfaces) {
      const RowMatrix& weights = surface->interpolation;
      for (const auto& group : surface->groups) {
        if (group_out_of_reach(c, group, x)) continue;
        for (int vertex : group.vertices) {
          const DistanceSample s = c.distance->evaluate(interpolate(weights, vertex, x));
          if (s.distance >= c.law.margin) continue;
          const Eigen::Vector3d velocity =
              c.damping > 0.0 ? interpolate(weights, vertex, v) : Eigen::Vector3d::Zero().eval();
          const Eigen::Vector3d f = point_force(c, s, velocity);
          for (RowMatrix::InnerIterator it(weights, vertex); it; ++it) force.segment<3>(3 * it.col()) += it.value() * f;
        }
      }
    }
  }
}

namespace {

/// A group's vertex tangents, N_i N_j K_v summed over its vertices into one
/// dense block per node pair first (the sparse matrix is touched once per
/// pair, not once per vertex).
void add_group_tangents(const Collider& c, const EmbeddedPoints& surface, const EmbeddedPoints::Group& group,
                        const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping) {
  if (group_out_of_reach(c, group, x)) return;
  const int n = static_cast<int>(group.nodes.size());
  Eigen::MatrixXd k_sum, d_sum;
  Eigen::VectorXd w(n);
  Eigen::Matrix3d k, d;
  for (int vertex : group.vertices) {
    const DistanceSample s = c.distance->evaluate(interpolate(surface.interpolation, vertex, x));
    if (s.distance >= c.law.margin) continue;
    if (k_sum.size() == 0) k_sum = d_sum = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    point_tangents(c, s, k, d);
    // the row's entries follow the group's node order (both sorted by column)
    int i = 0;
    for (RowMatrix::InnerIterator it(surface.interpolation, vertex); it; ++it) w[i++] = it.value();
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        k_sum.block<3, 3>(3 * a, 3 * b) += w[a] * w[b] * k;
        if (c.damping > 0.0) d_sum.block<3, 3>(3 * a, 3 * b) += w[a] * w[b] * d;
      }
  }
  if (k_sum.size() == 0) return;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      stiffness.add(group.nodes[a], group.nodes[b], k_sum.block<3, 3>(3 * a, 3 * b));
      if (c.damping > 0.0) damping.add(group.nodes[a], group.nodes[b], d_sum.block<3, 3>(3 * a, 3 * b));
    }
}

}  // namespace

void ContactSet::add_tangents(const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness,
                              fem::NodalBlockWriter& damping) const {
  Eigen::Matrix3d k, d;
  for (const Collider& c : m_colliders) {
    for (int node : c.nodes) {
      const DistanceSample s = c.distance->evaluate(x.segment<3>(3 * node));
      if (s.distance >= c.law.margin) continue;
      point_tangents(c, s, k, d);
      stiffness.add(node, node, k);
      if (c.damping > 0.0) damping.add(node, node, d);
    }
    for (const auto& surface : c.surfaces)
      for (const auto& group : surface->groups) add_group_tangents(c, *surface, group, x, stiffness, damping);
  }
}

std::vector<Penetration> ContactSet::penetrations(const Eigen::VectorXd& x) const {
  std::vector<Penetration> out;
  for (const Collider& c : m_colliders) {
    Penetration p;
    for (int node : c.nodes) {
      const double d = c.distance->evaluate(x.segment<3>(3 * node)).distance;
      p.nodes = std::max(p.nodes, -d);
      p.closest_distance = std::min(p.closest_distance, d);
    }
    for (const auto& surface : c.surfaces) {
      for (int vertex = 0; vertex < surface->interpolation.rows(); ++vertex) {
        const double d = c.distance->evaluate(interpolate(surface->interpolation, vertex, x)).distance;
        p.vertices = std::max(p.vertices, -d);
        p.closest_distance = std::min(p.closest_distance, d);
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace myofem::contact
