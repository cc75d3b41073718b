#include "muscle/fiber_bundle.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "fem/element_geometry.hpp"
#include "fem/element_matrices.hpp"
#include "fem/hex20.hpp"
#include "muscle/series_chains.hpp"
#include "muscle/zajac_curves.hpp"

namespace myofem::muscle {

namespace {

constexpr double min_length = 1e-12;  // cm; below this a fiber has no direction

Eigen::Vector3d node_position(const Eigen::VectorXd& x, int node) { return x.segment<3>(3 * node); }

/// Tension and its partial derivatives for one fiber.
struct TensionDerivatives {
  double tension;
  double d_length;  ///< dT/dl, dyne/cm
  double d_speed;   ///< dT/d(dl/dt), dyne s/cm
};

TensionDerivatives fiber_tension(const Fiber& fiber, const FiberProperties& p, double length, double speed,
                                 double activation) {
  const double scale = fiber.max_force * std::cos(p.pennation) * p.applied_fraction;
  const double l_norm = length / fiber.rest_length;
  const double v_scale = fiber.rest_length * p.max_shortening_velocity;
  const CurveValue active = active_force_length(l_norm);
  const CurveValue passive = passive_force_length(l_norm);
  const CurveValue velocity = p.force_velocity ? force_velocity(speed / v_scale) : CurveValue{1.0, 0.0};
  return {scale * (activation * active.value * velocity.value + passive.value),
          scale * (activation * active.slope * velocity.value + passive.slope) / fiber.rest_length,
          scale * activation * active.value * velocity.slope / v_scale};
}

}  // namespace

namespace {

/// A fiber segment: an element edge half, node to mid-node.
struct Segment {
  int node_a;
  int node_b;
  double served_volume;  ///< cm^3: 1/8 of each brick it lies on
  double rest_length;    ///< cm
};

/// The segments along natural direction `direction` of the elements, in
/// order of first appearance, and the elements' total volume.
std::vector<Segment> collect_segments(const fem::Mesh& mesh, const std::vector<int>& elements,
                                      const std::vector<int>& directions, double& total_volume) {
  const auto rule = fem::gauss_hex(3);
  std::vector<Segment> segments;
  std::map<std::pair<int, int>, int> index;  // (lower node, higher node) -> segment: either orientation is one edge
  total_volume = 0.0;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const int e = elements[i], direction = directions[i];
    const double volume = fem::element_volume(fem::reference_shapes(mesh.element_coords(e), rule));
    total_volume += volume;
    for (int edge_index : fem::hex20::edges_along[direction]) {
      const auto& edge = fem::hex20::edges[edge_index];
      for (auto [a, b] : {std::pair{edge.first, edge.mid}, std::pair{edge.mid, edge.second}}) {
        const int na = mesh.elements(e, a), nb = mesh.elements(e, b);
        auto [it, inserted] = index.emplace(std::pair{std::min(na, nb), std::max(na, nb)}, static_cast<int>(segments.size()));
        if (inserted) segments.push_back({na, nb, 0.0, (mesh.nodes.row(nb) - mesh.nodes.row(na)).norm()});
        segments[it->second].served_volume += volume / (2.0 * fem::hex20::edges_along[direction].size());
      }
    }
  }
  for (const Segment& s : segments)
    if (!(s.rest_length > min_length) || !(s.served_volume > 0.0))
      throw std::invalid_argument("fiber segment between nodes " + std::to_string(mesh.node_ids[s.node_a]) + " and " +
                                  std::to_string(mesh.node_ids[s.node_b]) + " has no length or serves no volume");
  return segments;
}

Eigen::Vector3d unit_direction(const fem::Mesh& mesh, const Segment& s) {
  return (mesh.nodes.row(s.node_b) - mesh.nodes.row(s.node_a)).transpose().normalized();
}

/// The muscle's line of action: the mean fiber direction, each segment
/// counted in the orientation of the principal one (so that segments of
/// opposite orientation do not cancel).
Eigen::Vector3d line_of_action(const fem::Mesh& mesh, const std::vector<Segment>& segments) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Segment& s : segments) scatter += unit_direction(mesh, s) * unit_direction(mesh, s).transpose();
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Segment& s : segments) {
    const Eigen::Vector3d d = unit_direction(mesh, s);
    mean += d.dot(principal) < 0.0 ? -d : d;
  }
  return mean.normalized();
}

/// Extent of the segments' nodes along `axis`, cm.
double extent_along(const fem::Mesh& mesh, const std::vector<Segment>& segments, const Eigen::Vector3d& axis) {
  double lo = 1e300, hi = -1e300;
  for (const Segment& s : segments)
    for (int n : {s.node_a, s.node_b}) {
      const double along = mesh.nodes.row(n).dot(axis);
      lo = std::min(lo, along);
      hi = std::max(hi, along);
    }
  return hi - lo;
}

/// The axial interval every connected fiber network crosses: from the
/// highest of their lower ends to the lowest of their upper ends along
/// `axis` (the whole extent where they do not overlap).
std::pair<double, double> common_span(const fem::Mesh& mesh, const std::vector<Segment>& segments,
                                      const Eigen::Vector3d& axis) {
  std::map<int, int> root;  // union-find over the segments' nodes
  std::function<int(int)> find = [&](int n) {
    auto it = root.emplace(n, n).first;
    return it->second == n ? n : it->second = find(it->second);
  };
  for (const Segment& s : segments) root[find(s.node_a)] = find(s.node_b);
  std::map<int, std::pair<double, double>> span;  // network -> its lowest and highest node along axis
  for (const Segment& s : segments)
    for (int n : {s.node_a, s.node_b}) {
      const double along = mesh.nodes.row(n).dot(axis);
      auto [it, inserted] = span.emplace(find(n), std::pair{along, along});
      it->second = {std::min(it->second.first, along), std::max(it->second.second, along)};
    }
  double lo = -1e300, hi = 1e300, low_end = 1e300, high_end = -1e300;
  for (const auto& [network, range] : span) {
    lo = std::max(lo, range.first);
    hi = std::min(hi, range.second);
    low_end = std::min(low_end, range.first);
    high_end = std::max(high_end, range.second);
  }
  return hi > lo ? std::pair{lo, hi} : std::pair{low_end, high_end};
}

/// The series split's F0 of every segment (see make_edge_fibers).
std::vector<double> series_split(const fem::Mesh& mesh, const std::vector<Segment>& segments, double max_force,
                                 double fiber_length, const Eigen::Vector3d& axis, double extent) {
  std::vector<std::pair<int, int>> pairs;
  for (const Segment& s : segments) pairs.emplace_back(s.node_a, s.node_b);
  const std::vector<int> chain = series_chains(pairs);
  const int num_chains = chain.empty() ? 0 : *std::max_element(chain.begin(), chain.end()) + 1;
  std::vector<double> chain_volume(num_chains, 0.0), chain_length(num_chains, 0.0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    chain_volume[chain[s]] += segments[s].served_volume;
    chain_length[chain[s]] += segments[s].rest_length;
  }
  auto section = [&](std::size_t s) { return chain_volume[chain[s]] / chain_length[chain[s]]; };
  // S: sum over a cut of the chains' sections times cos(theta), averaged over
  // the cuts in the span that every fiber network crosses
  const auto [lo, hi] = common_span(mesh, segments, axis);
  double projected_section = 0.0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const double ta = mesh.nodes.row(segments[s].node_a).dot(axis), tb = mesh.nodes.row(segments[s].node_b).dot(axis);
    const double inside = std::max(0.0, std::min(hi, std::max(ta, tb)) - std::max(lo, std::min(ta, tb)));
    const double cos_theta = std::abs(tb - ta) / segments[s].rest_length;
    projected_section += section(s) * cos_theta * inside;
  }
  projected_section /= hi - lo;
  std::vector<double> f0(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s)
    f0[s] = max_force * (fiber_length / extent) * section(s) / projected_section;
  return f0;
}

}  // namespace

std::vector<int> natural_directions_along(const fem::Mesh& mesh, const std::vector<int>& elements,
                                          const Eigen::Vector3d& axis) {
  const Eigen::Vector3d unit = axis.normalized();
  std::vector<int> directions;
  for (int e : elements) {
    int best = 0;
    double best_alignment = -1.0;
    for (int d = 0; d < 3; ++d) {
      double alignment = 0.0;
      for (int edge_index : fem::hex20::edges_along[d]) {
        const auto& edge = fem::hex20::edges[edge_index];
        const Eigen::Vector3d along = mesh.nodes.row(mesh.elements(e, edge.second)) - mesh.nodes.row(mesh.elements(e, edge.first));
        if (along.norm() > 0.0) alignment += std::abs(along.normalized().dot(unit));
      }
      if (alignment > best_alignment + 1e-12) {
        best = d;
        best_alignment = alignment;
      }
    }
    directions.push_back(best);
  }
  return directions;
}

std::vector<Fiber> make_edge_fibers(const fem::Mesh& mesh, const std::vector<int>& elements, int direction,
                                    double max_isometric_force, ForceSplit split, double fiber_length) {
  if (direction < 0 || direction > 2) throw std::invalid_argument("fiber direction must be 0, 1 or 2");
  return make_edge_fibers(mesh, elements, std::vector<int>(elements.size(), direction), max_isometric_force, split,
                          fiber_length);
}

std::vector<Fiber> make_edge_fibers(const fem::Mesh& mesh, const std::vector<int>& elements,
                                    const std::vector<int>& directions, double max_isometric_force, ForceSplit split,
                                    double fiber_length) {
  if (directions.size() != elements.size()) throw std::invalid_argument("one fiber direction per element is needed");
  for (int d : directions)
    if (d < 0 || d > 2) throw std::invalid_argument("fiber direction must be 0, 1 or 2");
  double total_volume = 0.0;
  const std::vector<Segment> segments = collect_segments(mesh, elements, directions, total_volume);
  if (segments.empty()) return {};

  const Eigen::Vector3d axis = line_of_action(mesh, segments);
  const double extent = extent_along(mesh, segments, axis);
  if (fiber_length <= 0.0) fiber_length = extent;
  const double pcsa = total_volume / fiber_length;

  std::vector<double> f0(segments.size());
  if (split == ForceSplit::series) {
    f0 = series_split(mesh, segments, max_isometric_force, fiber_length, axis, extent);
  } else {
    for (std::size_t s = 0; s < segments.size(); ++s)
      f0[s] = split == ForceSplit::paper ? max_isometric_force / static_cast<double>(segments.size())
                                         : max_isometric_force * (segments[s].served_volume / segments[s].rest_length) / pcsa;
  }
  std::vector<Fiber> fibers;
  for (std::size_t s = 0; s < segments.size(); ++s)
    fibers.push_back({segments[s].node_a, segments[s].node_b, segments[s].rest_length, f0[s]});
  return fibers;
}

FiberBundle::FiberBundle(std::vector<Fiber> fibers, const FiberProperties& properties)
    : m_fibers(std::move(fibers)), m_properties(properties) {}

FiberState FiberBundle::state(int i, const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation) const {
  const Fiber& f = m_fibers[i];
  const Eigen::Vector3d r = node_position(x, f.node_b) - node_position(x, f.node_a);
  const double length = r.norm();
  const double speed = length > min_length ? r.dot(node_position(v, f.node_b) - node_position(v, f.node_a)) / length : 0.0;
  const auto t = fiber_tension(f, m_properties, length, speed, activation);
  return {length / f.rest_length, speed / (f.rest_length * m_properties.max_shortening_velocity), t.tension};
}

void FiberBundle::add_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation,
                             Eigen::VectorXd& force) const {
  for (const Fiber& f : m_fibers) {
    const Eigen::Vector3d r = node_position(x, f.node_b) - node_position(x, f.node_a);
    const double length = r.norm();
    if (length < min_length) continue;
    const Eigen::Vector3d d = r / length;
    const double speed = d.dot(node_position(v, f.node_b) - node_position(v, f.node_a));
    const double tension = fiber_tension(f, m_properties, length, speed, activation).tension;
    // tension pulls the two nodes toward each other
    force.segment<3>(3 * f.node_a) += tension * d;
    force.segment<3>(3 * f.node_b) -= tension * d;
  }
}

void FiberBundle::add_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation,
                               fem::NodalBlockWriter& stiffness, fem::NodalBlockWriter& damping) const {
  for (const Fiber& f : m_fibers) {
    const Eigen::Vector3d r = node_position(x, f.node_b) - node_position(x, f.node_a);
    const double length = r.norm();
    if (length < min_length) continue;
    const Eigen::Vector3d d = r / length;
    const Eigen::Vector3d w = node_position(v, f.node_b) - node_position(v, f.node_a);
    const double speed = d.dot(w);
    const auto t = fiber_tension(f, m_properties, length, speed, activation);
    const Eigen::Matrix3d transverse = Eigen::Matrix3d::Identity() - d * d.transpose();
    // dT/dr = T_l d^T + T_v (d(d.w)/dr)^T, with d(d.w)/dr = (I - d d^T) w / l
    const Eigen::RowVector3d dtension_dr = t.d_length * d.transpose() + t.d_speed * (transverse * w).transpose() / length;
    // G = d(T d)/dr: the force on node a as a function of r = x_b - x_a
    const Eigen::Matrix3d g = d * dtension_dr + t.tension * transverse / length;
    stiffness.add_pair(f.node_a, f.node_b, g);
    damping.add_pair(f.node_a, f.node_b, t.d_speed * d * d.transpose());
  }
}

namespace {

/// d(T d)/dr of a fiber at rest velocity; false when it has no direction.
bool rest_block(const Fiber& f, const FiberProperties& p, const Eigen::VectorXd& x, double activation,
                Eigen::Matrix3d& block) {
  const Eigen::Vector3d r = x.segment<3>(3 * f.node_b) - x.segment<3>(3 * f.node_a);
  const double length = r.norm();
  if (length < min_length) return false;
  const Eigen::Vector3d d = r / length;
  const auto t = fiber_tension(f, p, length, 0.0, activation);
  block = t.d_length * d * d.transpose() + t.tension / length * (Eigen::Matrix3d::Identity() - d * d.transpose());
  return true;
}

}  // namespace

void FiberBundle::add_stiffness_damping(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double activation,
                                        double beta, Eigen::VectorXd& force) const {
  Eigen::Matrix3d g;
  for (const Fiber& f : m_fibers) {
    if (!rest_block(f, m_properties, x, activation, g)) continue;
    const Eigen::Vector3d pull = beta * g * (v.segment<3>(3 * f.node_a) - v.segment<3>(3 * f.node_b));
    force.segment<3>(3 * f.node_a) -= pull;
    force.segment<3>(3 * f.node_b) += pull;
  }
}

void FiberBundle::add_rest_stiffness(const Eigen::VectorXd& x, double activation, fem::NodalBlockWriter& writer) const {
  Eigen::Matrix3d g;
  for (const Fiber& f : m_fibers)
    if (rest_block(f, m_properties, x, activation, g)) writer.add_pair(f.node_a, f.node_b, g);
}

Eigen::Vector3d FiberBundle::pull(int i, const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b,
                                  const Eigen::Vector3d& v_a, const Eigen::Vector3d& v_b, double activation,
                                  double beta) const {
  const Fiber& f = m_fibers[static_cast<std::size_t>(i)];
  const Eigen::Vector3d r = x_b - x_a;
  const double length = r.norm();
  if (length < min_length) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = r / length;
  const double speed = d.dot(v_b - v_a);
  Eigen::Vector3d force = fiber_tension(f, m_properties, length, speed, activation).tension * d;
  if (beta > 0.0) {
    const auto rest = fiber_tension(f, m_properties, length, 0.0, activation);
    const Eigen::Matrix3d g =
        rest.d_length * d * d.transpose() + rest.tension / length * (Eigen::Matrix3d::Identity() - d * d.transpose());
    force -= beta * g * (v_a - v_b);
  }
  return force;
}

void FiberBundle::pair_tangents(int i, const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b,
                                const Eigen::Vector3d& v_a, const Eigen::Vector3d& v_b, double activation,
                                double beta, Eigen::Matrix3d& stiffness, Eigen::Matrix3d& damping) const {
  const Fiber& f = m_fibers[static_cast<std::size_t>(i)];
  const Eigen::Vector3d r = x_b - x_a;
  const double length = r.norm();
  stiffness.setZero();
  damping.setZero();
  if (length < min_length) return;
  const Eigen::Vector3d d = r / length;
  const Eigen::Vector3d w = v_b - v_a;
  const auto t = fiber_tension(f, m_properties, length, d.dot(w), activation);
  const Eigen::Matrix3d transverse = Eigen::Matrix3d::Identity() - d * d.transpose();
  const Eigen::RowVector3d dtension_dr = t.d_length * d.transpose() + t.d_speed * (transverse * w).transpose() / length;
  stiffness = d * dtension_dr + t.tension * transverse / length;
  damping = t.d_speed * d * d.transpose();
  if (beta > 0.0) {
    const auto rest = fiber_tension(f, m_properties, length, 0.0, activation);
    damping += beta * (rest.d_length * d * d.transpose() + rest.tension / length * transverse);
  }
}

double FiberBundle::mean_length_norm(const Eigen::VectorXd& x) const {
  if (m_fibers.empty()) return 0.0;
  double sum = 0.0;
  for (const Fiber& f : m_fibers)
    sum += (node_position(x, f.node_b) - node_position(x, f.node_a)).norm() / f.rest_length;
  return sum / static_cast<double>(m_fibers.size());
}

}  // namespace myofem::muscle
