#include "contact/contact_set.hpp"

#include <algorithm>

namespace myofem::contact {

namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// The embedded vertex's position and velocity from its host nodes.
void interpolate(const RowMatrix& weights, int vertex, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                 Eigen::Vector3d& position, Eigen::Vector3d& velocity) {
  position.setZero();
  velocity.setZero();
  for (RowMatrix::InnerIterator it(weights, vertex); it; ++it) {
    position += it.value() * x.segment<3>(3 * it.col());
    velocity += it.value() * v.segment<3>(3 * it.col());
  }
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

}  // namespace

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
      Eigen::Vector3d position, velocity;
      for (int vertex = 0; vertex < weights.rows(); ++vertex) {
        interpolate(weights, vertex, x, v, position, velocity);
        const DistanceSample s = c.distance->evaluate(position);
        if (s.distance >= c.law.margin) continue;
        const Eigen::Vector3d f = point_force(c, s, velocity);
        for (RowMatrix::InnerIterator it(weights, vertex); it; ++it) force.segment<3>(3 * it.col()) += it.value() * f;
      }
    }
  }
}

void ContactSet::add_tangents(const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness,
                              fem::NodalBlockWriter& damping) const {
  const Eigen::VectorXd no_velocity = Eigen::VectorXd::Zero(x.size());
  Eigen::Matrix3d k, d;
  for (const Collider& c : m_colliders) {
    for (int node : c.nodes) {
      const DistanceSample s = c.distance->evaluate(x.segment<3>(3 * node));
      if (s.distance >= c.law.margin) continue;
      point_tangents(c, s, k, d);
      stiffness.add(node, node, k);
      if (c.damping > 0.0) damping.add(node, node, d);
    }
    for (const auto& surface : c.surfaces) {
      const RowMatrix& weights = surface->interpolation;
      Eigen::Vector3d position, velocity;
      for (int vertex = 0; vertex < weights.rows(); ++vertex) {
        interpolate(weights, vertex, x, no_velocity, position, velocity);
        const DistanceSample s = c.distance->evaluate(position);
        if (s.distance >= c.law.margin) continue;
        point_tangents(c, s, k, d);
        for (RowMatrix::InnerIterator i(weights, vertex); i; ++i)
          for (RowMatrix::InnerIterator j(weights, vertex); j; ++j) {
            const double w = i.value() * j.value();
            stiffness.add(static_cast<int>(i.col()), static_cast<int>(j.col()), w * k);
            if (c.damping > 0.0) damping.add(static_cast<int>(i.col()), static_cast<int>(j.col()), w * d);
          }
      }
    }
  }
}

std::vector<Penetration> ContactSet::penetrations(const Eigen::VectorXd& x) const {
  std::vector<Penetration> out;
  const Eigen::VectorXd no_velocity = Eigen::VectorXd::Zero(x.size());
  for (const Collider& c : m_colliders) {
    Penetration p;
    for (int node : c.nodes) {
      const double d = c.distance->evaluate(x.segment<3>(3 * node)).distance;
      p.nodes = std::max(p.nodes, -d);
      p.closest_distance = std::min(p.closest_distance, d);
    }
    for (const auto& surface : c.surfaces) {
      Eigen::Vector3d position, velocity;
      for (int vertex = 0; vertex < surface->interpolation.rows(); ++vertex) {
        interpolate(surface->interpolation, vertex, x, no_velocity, position, velocity);
        const double d = c.distance->evaluate(position).distance;
        p.vertices = std::max(p.vertices, -d);
        p.closest_distance = std::min(p.closest_distance, d);
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace myofem::contact
