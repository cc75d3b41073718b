#include "contact/muscle_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace myofem::contact {

struct MuscleContact::Contact {
  int target = -1;              // the body the point is in contact with
  const int* hosts = nullptr;   // the point's host nodes, combined indices
  const double* weights = nullptr;
  int num_hosts = 0;
  Eigen::Vector3d position;     // cm
  DeformedBoundary::Hit hit;    // on the target (its own node indices)
  long batch = 0;               // the same for points of one host group and target
};

struct MuscleContact::Local {
  std::vector<int> nodes;  // the candidates' nodes (combined indices): local slots 1, 2, ...
  double distance = 0.0;   // the closest's signed distance, cm
  BlendedPenalty penalty;
};

MuscleContact::MuscleContact(std::vector<ContactBody> bodies, PenaltyLaw law, double damping, double blend)
    : m_bodies(std::move(bodies)), m_law(law), m_damping(damping), m_blend(blend < 0.0 ? 0.1 * law.margin : blend) {
  for (const ContactBody& body : m_bodies) {
    if (body.rest_positions.size() % 3 != 0)
      throw std::invalid_argument("body '" + body.name + "': rest positions are not 3 per node");
    m_num_nodes = std::max(m_num_nodes, body.first_node + static_cast<int>(body.rest_positions.size() / 3));
    try {
      m_boundaries.emplace_back(body.faces, body.rest_positions);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("body '" + body.name + "': " + e.what());
    }
    m_boundary_nodes.push_back(m_boundaries.back().nodes());
    std::vector<std::vector<int>> hosts;
    for (const auto& surface : body.surfaces)
      for (const auto& group : surface->groups) {
        hosts.push_back(group.nodes);
        for (int& node : hosts.back()) node += body.first_node;
      }
    m_group_hosts.push_back(std::move(hosts));
  }
  // the separation bounds' groups: each boundary node alone, then the surfaces' vertex groups
  std::vector<std::vector<SeparationBounds::Group>> groups(m_bodies.size());
  std::vector<std::vector<int>> targets(m_bodies.size());
  for (std::size_t a = 0; a < m_bodies.size(); ++a) {
    const int first = m_bodies[a].first_node;
    for (int node : m_boundary_nodes[a]) {
      groups[a].push_back({{first + node}, {1.0}});
      targets[a].push_back(first + node);
    }
    int group_index = 0;
    for (const auto& surface : m_bodies[a].surfaces)
      for (const auto& group : surface->groups) {
        SeparationBounds::Group bounded{m_group_hosts[a][group_index++], {}};
        for (int vertex : group.vertices) {
          double spread = 0.0;
          for (EmbeddedPoints::Weights::InnerIterator w(surface->interpolation, vertex); w; ++w) spread += std::abs(w.value());
          bounded.spreads.push_back(spread);
        }
        groups[a].push_back(std::move(bounded));
      }
  }
  // re-based after moving twice the margin: a point's bound then loses at most that
  const double skin = std::max(2.0 * m_law.margin, 1e-3);
  m_bounds = std::make_unique<SeparationBounds>(std::move(groups), std::move(targets), skin);
}

void MuscleContact::refit(const Eigen::VectorXd& x) const {
  for (std::size_t b = 0; b < m_bodies.size(); ++b)
    m_boundaries[b].refit(x.segment(3 * m_bodies[b].first_node, m_bodies[b].rest_positions.size()));
}

template <class Visit>
void MuscleContact::for_each_contact(const Eigen::VectorXd& x, double reach, Visit&& visit) const {
  static constexpr double one = 1.0;
  SeparationBounds& bounds = *m_bounds;
  bounds.start(x);
  long batch = 0;
  Contact c;
  for (std::size_t a = 0; a < m_bodies.size(); ++a) {
    const ContactBody& body = m_bodies[a];
    const int body_index = static_cast<int>(a);
    for (std::size_t b = 0; b < m_bodies.size(); ++b) {
      if (a == b) continue;
      const DeformedBoundary& target = m_boundaries[b];
      const int target_index = static_cast<int>(b);
      c.target = target_index;
      // the boundary nodes, one point (and one bounds group) each
      int group = 0;
      for (int node : m_boundary_nodes[a]) {
        const int own = group++;
        ++batch;
        if (bounds.group_clear(body_index, own, target_index, reach)) continue;
        const int combined = body.first_node + node;
        c.position = x.segment<3>(3 * combined);
        const double gap = target.box_gap(c.position);
        if (gap > 0.0) bounds.record_group(body_index, own, target_index, gap);
        if (!target.may_reach(c.position, 0.0, reach)) continue;
        c.hit = target.closest(c.position);
        if (c.hit.distance > 0.0) bounds.record_group(body_index, own, target_index, c.hit.distance);
        if (c.hit.distance >= reach) continue;
        c.hosts = &combined, c.weights = &one, c.num_hosts = 1, c.batch = batch;
        visit(c);
      }
      // the surfaces' vertices, by groups that share host nodes
      int group_index = 0;
      for (const auto& surface : body.surfaces) {
        const EmbeddedPoints::Weights& interpolation = surface->interpolation;
        for (const auto& points : surface->groups) {
          const std::vector<int>& hosts = m_group_hosts[a][group_index++];
          const int own = group++;
          ++batch;
          if (bounds.group_clear(body_index, own, target_index, reach)) continue;
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (int node : hosts) centre += x.segment<3>(3 * node);
          centre /= static_cast<double>(hosts.size());
          double radius = 0.0;
          for (int node : hosts) radius = std::max(radius, (x.segment<3>(3 * node) - centre).norm());
          radius *= points.spread;
          const double gap = target.box_gap(centre) - radius;
          if (gap > 0.0) bounds.record_group(body_index, own, target_index, gap);
          if (!target.may_reach(centre, radius, reach)) continue;
          const double centre_distance = target.closest(centre).distance;
          if (centre_distance - radius > 0.0) bounds.record_group(body_index, own, target_index, centre_distance - radius);
          if (centre_distance - radius >= reach) continue;
          for (std::size_t k = 0; k < points.vertices.size(); ++k) {
            const int point = static_cast<int>(k);
            if (bounds.point_clear(body_index, own, point, target_index, reach)) continue;
            const int start = interpolation.outerIndexPtr()[points.vertices[k]];
            const double* weights = interpolation.valuePtr() + start;
            c.position.setZero();
            for (std::size_t h = 0; h < hosts.size(); ++h) c.position += weights[h] * x.segment<3>(3 * hosts[h]);
            // d is 1-Lipschitz: d(x) >= d(centre) - |x - centre|
            const double lipschitz = centre_distance - (c.position - centre).norm();
            if (lipschitz > 0.0) bounds.record_point(body_index, own, point, target_index, lipschitz);
            if (lipschitz >= reach) continue;
            const double vertex_gap = target.box_gap(c.position);
            if (vertex_gap > 0.0) bounds.record_point(body_index, own, point, target_index, vertex_gap);
            if (!target.may_reach(c.position, 0.0, reach)) continue;
            c.hit = target.closest(c.position);
            if (c.hit.distance > 0.0) bounds.record_point(body_index, own, point, target_index, c.hit.distance);
            if (c.hit.distance >= reach) continue;
            c.hosts = hosts.data(), c.weights = weights, c.num_hosts = static_cast<int>(hosts.size());
            c.batch = batch;
            visit(c);
          }
          bounds.settle(body_index, own, target_index);
        }
      }
    }
  }
}

void MuscleContact::evaluate(const Contact& c, bool with_hessian, Local& out) const {
  const DeformedBoundary& target = m_boundaries[c.target];
  const int first = m_bodies[c.target].first_node;
  out.nodes.clear();
  out.distance = c.hit.distance;
  const double sign = c.hit.distance < 0.0 ? -1.0 : 1.0;
  // the candidates: every triangle whose blend weight can matter (e^-36 ~ 2e-16 beyond)
  if (m_blend > 0.0) {
    const double radius = std::sqrt(c.hit.distance * c.hit.distance + 36.0 * m_blend * m_blend);
    target.within(c.position, radius, m_hits);
  } else {
    m_hits.assign(1, c.hit);
  }
  for (const auto& hit : m_hits)
    for (int node : hit.nodes)
      if (std::find(out.nodes.begin(), out.nodes.end(), first + node) == out.nodes.end()) out.nodes.push_back(first + node);
  const int size = 3 * (1 + static_cast<int>(out.nodes.size()));
  m_candidates.resize(m_hits.size());
  for (std::size_t t = 0; t < m_hits.size(); ++t) {
    const PointTriangleDistance d = target.distance(c.position, m_hits[t], with_hessian);
    // measured on the point's side: the closest's sign times |d_t|
    const double flip = (d.distance < 0.0 ? -1.0 : 1.0) * sign;
    PenaltyCandidate& candidate = m_candidates[t];
    candidate.distance = flip * d.distance;
    candidate.gradient.setZero(size);
    if (with_hessian) candidate.hessian.setZero(size, size);
    int slot[4] = {0, 0, 0, 0};
    for (int j = 0; j < 3; ++j)
      slot[1 + j] = 1 + static_cast<int>(std::find(out.nodes.begin(), out.nodes.end(), first + m_hits[t].nodes[j]) -
                                         out.nodes.begin());
    for (int a = 0; a < 4; ++a) {
      candidate.gradient.segment<3>(3 * slot[a]) = flip * d.gradient.segment<3>(3 * a);
      if (!with_hessian) continue;
      for (int b = 0; b < 4; ++b)
        candidate.hessian.block<3, 3>(3 * slot[a], 3 * slot[b]) += flip * d.hessian.block<3, 3>(3 * a, 3 * b);
    }
  }
  out.penalty = m_blend > 0.0 ? blended_penalty(m_law, m_blend, m_candidates, with_hessian)
                              : blended_penalty(m_law, 1.0, m_candidates, with_hessian);
}

void MuscleContact::add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& force) const {
  refit(x);
  Local local;
  for_each_contact(x, m_law.margin, [&](const Contact& c) {
    evaluate(c, false, local);
    // the force on y = [x; nodes] is -dE/dy, plus damping along the blended normal
    Eigen::VectorXd f = -local.penalty.gradient;
    if (m_damping > 0.0) {
      const Eigen::VectorXd& n = local.penalty.normal;
      double rate = 0.0;  // the normal rate of approach, n . y'
      for (int k = 0; k < c.num_hosts; ++k) rate += c.weights[k] * n.head<3>().dot(v.segment<3>(3 * c.hosts[k]));
      for (std::size_t j = 0; j < local.nodes.size(); ++j)
        rate += n.segment<3>(3 + 3 * j).dot(v.segment<3>(3 * local.nodes[j]));
      f -= (m_damping * m_law.engagement(local.distance) * rate) * n;
    }
    for (int k = 0; k < c.num_hosts; ++k) force.segment<3>(3 * c.hosts[k]) += c.weights[k] * f.head<3>();
    for (std::size_t j = 0; j < local.nodes.size(); ++j) force.segment<3>(3 * local.nodes[j]) += f.segment<3>(3 + 3 * j);
  });
}

namespace {

/// The tangent blocks of one host group's points against one body, summed
/// densely before they touch the sparse matrices: host-host (3h x 3h) and
/// host-node (3h x 3 per node of the other body); node-node blocks go straight in.
struct GroupTangents {
  long batch = -1;
  std::vector<int> hosts;
  Eigen::MatrixXd host_stiffness, host_damping;
  struct Cross {
    int node;
    Eigen::Matrix<double, Eigen::Dynamic, 3> stiffness, damping;
  };
  std::vector<Cross> cross;

  void start(long new_batch, const int* new_hosts, int num_hosts) {
    batch = new_batch;
    hosts.assign(new_hosts, new_hosts + num_hosts);
    host_stiffness.setZero(3 * num_hosts, 3 * num_hosts);
    host_damping.setZero(3 * num_hosts, 3 * num_hosts);
    cross.clear();
  }
  Cross& cross_of(int node) {
    for (Cross& c : cross)
      if (c.node == node) return c;
    const int rows = 3 * static_cast<int>(hosts.size());
    cross.push_back({node, Eigen::MatrixX3d::Zero(rows, 3), Eigen::MatrixX3d::Zero(rows, 3)});
    return cross.back();
  }
  void flush(fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping, bool with_damping) {
    const int n = static_cast<int>(hosts.size());
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        stiffness.add(hosts[a], hosts[b], host_stiffness.block<3, 3>(3 * a, 3 * b));
        if (with_damping) damping.add(hosts[a], hosts[b], host_damping.block<3, 3>(3 * a, 3 * b));
      }
    for (const Cross& c : cross)
      for (int a = 0; a < n; ++a) {
        const Eigen::Matrix3d k = c.stiffness.block<3, 3>(3 * a, 0);
        stiffness.add(hosts[a], c.node, k);
        stiffness.add(c.node, hosts[a], k.transpose());
        if (!with_damping) continue;
        const Eigen::Matrix3d d = c.damping.block<3, 3>(3 * a, 0);
        damping.add(hosts[a], c.node, d);
        damping.add(c.node, hosts[a], d.transpose());
      }
    batch = -1;
  }
};

}  // namespace

void MuscleContact::add_tangents(const Eigen::VectorXd& x, fem::NodalBlockWriter& stiffness,
                                 fem::NodalBlockWriter& damping) const {
  refit(x);
  const bool with_damping = m_damping > 0.0;
  GroupTangents group;
  Local local;
  for_each_contact(x, m_law.margin, [&](const Contact& c) {
    if (c.batch != group.batch) {
      if (group.batch >= 0) group.flush(stiffness, damping, with_damping);
      group.start(c.batch, c.hosts, c.num_hosts);
    }
    evaluate(c, true, local);
    // K = d^2E/dy^2, D = c e(d) n n^T
    const Eigen::MatrixXd& k = local.penalty.hessian;
    const Eigen::MatrixXd d = (m_damping * m_law.engagement(local.distance)) * local.penalty.normal *
                              local.penalty.normal.transpose();
    for (int b = 0; b < c.num_hosts; ++b)
      for (int a = 0; a < c.num_hosts; ++a) {
        const double w = c.weights[a] * c.weights[b];
        group.host_stiffness.block<3, 3>(3 * a, 3 * b) += w * k.topLeftCorner<3, 3>();
        if (with_damping) group.host_damping.block<3, 3>(3 * a, 3 * b) += w * d.topLeftCorner<3, 3>();
      }
    const int num_nodes = static_cast<int>(local.nodes.size());
    for (int j = 0; j < num_nodes; ++j) {
      GroupTangents::Cross& cross = group.cross_of(local.nodes[j]);
      for (int a = 0; a < c.num_hosts; ++a) {
        cross.stiffness.block<3, 3>(3 * a, 0) += c.weights[a] * k.block<3, 3>(0, 3 + 3 * j);
        if (with_damping) cross.damping.block<3, 3>(3 * a, 0) += c.weights[a] * d.block<3, 3>(0, 3 + 3 * j);
      }
      for (int i = 0; i < num_nodes; ++i) {
        stiffness.add(local.nodes[i], local.nodes[j], k.block<3, 3>(3 + 3 * i, 3 + 3 * j));
        if (with_damping) damping.add(local.nodes[i], local.nodes[j], d.block<3, 3>(3 + 3 * i, 3 + 3 * j));
      }
    }
  });
  if (group.batch >= 0) group.flush(stiffness, damping, with_damping);
}

std::vector<std::pair<int, int>> MuscleContact::coupled_node_pairs(const Eigen::VectorXd& x, double slack) const {
  refit(x);
  std::vector<std::pair<int, int>> pairs;
  Local local;
  for_each_contact(x, m_law.margin + slack, [&](const Contact& c) {
    // the candidates' nodes, as evaluate() gathers them (forces only: cheap)
    evaluate(c, false, local);
    for (int k = 0; k < c.num_hosts; ++k)
      for (int node : local.nodes) pairs.emplace_back(std::min(c.hosts[k], node), std::max(c.hosts[k], node));
    // the candidates' nodes with each other: they may lie on different elements
    for (int a : local.nodes)
      for (int b : local.nodes)
        if (a < b) pairs.emplace_back(a, b);
  });
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

double MuscleContact::deepest_penetration(const Eigen::VectorXd& x) const {
  refit(x);
  double deepest = 0.0;
  for_each_contact(x, 0.0, [&](const Contact& c) { deepest = std::max(deepest, -c.hit.distance); });
  return deepest;
}

double MuscleContact::closest_approach(const Eigen::VectorXd& x, double within) const {
  refit(x);
  double closest = std::numeric_limits<double>::infinity();
  for_each_contact(x, within, [&](const Contact& c) { closest = std::min(closest, c.hit.distance); });
  return closest;
}

}  // namespace myofem::contact
