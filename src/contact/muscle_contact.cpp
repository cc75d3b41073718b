#include "contact/muscle_contact.hpp"

#include <algorithm>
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

MuscleContact::MuscleContact(std::vector<ContactBody> bodies, PenaltyLaw law, double damping)
    : m_bodies(std::move(bodies)), m_law(law), m_damping(damping) {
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
}

void MuscleContact::refit(const Eigen::VectorXd& x) const {
  for (std::size_t b = 0; b < m_bodies.size(); ++b)
    m_boundaries[b].refit(x.segment(3 * m_bodies[b].first_node, m_bodies[b].rest_positions.size()));
}

template <class Visit>
void MuscleContact::for_each_contact(const Eigen::VectorXd& x, double reach, Visit&& visit) const {
  static constexpr double one = 1.0;
  long batch = 0;
  Contact c;
  for (std::size_t a = 0; a < m_bodies.size(); ++a) {
    const ContactBody& body = m_bodies[a];
    for (std::size_t b = 0; b < m_bodies.size(); ++b) {
      if (a == b) continue;
      const DeformedBoundary& target = m_boundaries[b];
      c.target = static_cast<int>(b);
      // the boundary nodes, one point each
      for (int node : m_boundary_nodes[a]) {
        const int combined = body.first_node + node;
        c.position = x.segment<3>(3 * combined);
        ++batch;
        if (!target.may_reach(c.position, 0.0, reach)) continue;
        c.hit = target.closest(c.position);
        if (c.hit.distance >= reach) continue;
        c.hosts = &combined, c.weights = &one, c.num_hosts = 1, c.batch = batch;
        visit(c);
      }
      // the surfaces' vertices, by groups that share host nodes
      int group_index = 0;
      for (const auto& surface : body.surfaces) {
        const EmbeddedPoints::Weights& interpolation = surface->interpolation;
        for (const auto& group : surface->groups) {
          const std::vector<int>& hosts = m_group_hosts[a][group_index++];
          ++batch;
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (int node : hosts) centre += x.segment<3>(3 * node);
          centre /= static_cast<double>(hosts.size());
          double radius = 0.0;
          for (int node : hosts) radius = std::max(radius, (x.segment<3>(3 * node) - centre).norm());
          radius *= group.spread;
          if (!target.may_reach(centre, radius, reach)) continue;
          const double centre_distance = target.closest(centre).distance;
          if (centre_distance - radius >= reach) continue;
          for (int vertex : group.vertices) {
            const int start = interpolation.outerIndexPtr()[vertex];
            const double* weights = interpolation.valuePtr() + start;
            c.position.setZero();
            for (std::size_t k = 0; k < hosts.size(); ++k) c.position += weights[k] * x.segment<3>(3 * hosts[k]);
            // d is 1-Lipschitz: d(x) >= d(centre) - |x - centre|
            if (centre_distance - (c.position - centre).norm() >= reach || !target.may_reach(c.position, 0.0, reach))
              continue;
            c.hit = target.closest(c.position);
            if (c.hit.distance >= reach) continue;
            c.hosts = hosts.data(), c.weights = weights, c.num_hosts = static_cast<int>(hosts.size());
            c.batch = batch;
            visit(c);
          }
        }
      }
    }
  }
}

void MuscleContact::add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& force) const {
  refit(x);
  for_each_contact(x, m_law.margin, [&](const Contact& c) {
    const PointTriangleDistance s = m_boundaries[c.target].distance(c.position, c.hit, false);
    const int first = m_bodies[c.target].first_node;
    double magnitude = m_law(s.distance).force;
    if (m_damping > 0.0) {
      // the normal rate of approach, g . y'
      double rate = 0.0;
      for (int k = 0; k < c.num_hosts; ++k) rate += c.weights[k] * s.normal.dot(v.segment<3>(3 * c.hosts[k]));
      for (int j = 0; j < 3; ++j) rate += s.gradient.segment<3>(3 + 3 * j).dot(v.segment<3>(3 * (first + c.hit.nodes[j])));
      magnitude -= m_damping * m_law.engagement(s.distance) * rate;
    }
    for (int k = 0; k < c.num_hosts; ++k) force.segment<3>(3 * c.hosts[k]) += c.weights[k] * magnitude * s.normal;
    for (int j = 0; j < 3; ++j)
      force.segment<3>(3 * (first + c.hit.nodes[j])) += magnitude * s.gradient.segment<3>(3 + 3 * j);
  });
}

namespace {

/// The tangent blocks of one host group's points against one body, summed
/// densely before they touch the sparse matrices: host-host (3h x 3h) and
/// host-corner (3h x 3 per corner node); corner-corner blocks go straight in.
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
  for_each_contact(x, m_law.margin, [&](const Contact& c) {
    if (c.batch != group.batch) {
      if (group.batch >= 0) group.flush(stiffness, damping, with_damping);
      group.start(c.batch, c.hosts, c.num_hosts);
    }
    const PointTriangleDistance s = m_boundaries[c.target].distance(c.position, c.hit, true);
    const auto value = m_law(s.distance);
    const Eigen::Matrix<double, 12, 12> gg = s.gradient * s.gradient.transpose();
    const Eigen::Matrix<double, 12, 12> k = -value.slope * gg - value.force * s.hessian;
    const Eigen::Matrix<double, 12, 12> d = m_damping * m_law.engagement(s.distance) * gg;
    const int first = m_bodies[c.target].first_node;
    for (int b = 0; b < c.num_hosts; ++b)
      for (int a = 0; a < c.num_hosts; ++a) {
        const double w = c.weights[a] * c.weights[b];
        group.host_stiffness.block<3, 3>(3 * a, 3 * b) += w * k.topLeftCorner<3, 3>();
        if (with_damping) group.host_damping.block<3, 3>(3 * a, 3 * b) += w * d.topLeftCorner<3, 3>();
      }
    for (int j = 0; j < 3; ++j) {
      const int corner = first + c.hit.nodes[j];
      GroupTangents::Cross& cross = group.cross_of(corner);
      for (int a = 0; a < c.num_hosts; ++a) {
        cross.stiffness.block<3, 3>(3 * a, 0) += c.weights[a] * k.block<3, 3>(0, 3 + 3 * j);
        if (with_damping) cross.damping.block<3, 3>(3 * a, 0) += c.weights[a] * d.block<3, 3>(0, 3 + 3 * j);
      }
      for (int i = 0; i < 3; ++i) {
        const int other = first + c.hit.nodes[i];
        stiffness.add(other, corner, k.block<3, 3>(3 + 3 * i, 3 + 3 * j));
        if (with_damping) damping.add(other, corner, d.block<3, 3>(3 + 3 * i, 3 + 3 * j));
      }
    }
  });
  if (group.batch >= 0) group.flush(stiffness, damping, with_damping);
}

std::vector<std::pair<int, int>> MuscleContact::coupled_node_pairs(const Eigen::VectorXd& x, double slack) const {
  refit(x);
  std::vector<std::pair<int, int>> pairs;
  for_each_contact(x, m_law.margin + slack, [&](const Contact& c) {
    const int first = m_bodies[c.target].first_node;
    for (int k = 0; k < c.num_hosts; ++k)
      for (int j = 0; j < 3; ++j) {
        const int corner = first + c.hit.nodes[j];
        pairs.emplace_back(std::min(c.hosts[k], corner), std::max(c.hosts[k], corner));
      }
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

}  // namespace myofem::contact
