#include "muscle/fiber_bundle.hpp"

#include <map>
#include <stdexcept>

#include "fem/element_geometry.hpp"
#include "fem/element_matrices.hpp"
#include "fem/hex20.hpp"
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

std::vector<Fiber> make_edge_fibers(const fem::Mesh& mesh, const std::vector<int>& elements, int direction,
                                    double max_isometric_force, ForceSplit split, double fiber_length) {
  if (direction < 0 || direction > 2) throw std::invalid_argument("fiber direction must be 0, 1 or 2");
  const auto rule = fem::gauss_hex(3);

  // each segment (node pair) collects the volume it serves: 1/8 of each brick
  std::map<std::pair<int, int>, double> served_volume;
  std::vector<std::pair<int, int>> order;
  double total_volume = 0.0;
  for (int e : elements) {
    const double volume = fem::element_volume(fem::reference_shapes(mesh.element_coords(e), rule));
    total_volume += volume;
    for (int edge_index : fem::hex20::edges_along[direction]) {
      const auto& edge = fem::hex20::edges[edge_index];
      for (auto [a, b] : {std::pair{edge.first, edge.mid}, std::pair{edge.mid, edge.second}}) {
        const std::pair<int, int> key{mesh.elements(e, a), mesh.elements(e, b)};
        auto [it, inserted] = served_volume.emplace(key, 0.0);
        if (inserted) order.push_back(key);
        it->second += volume / (2.0 * fem::hex20::edges_along[direction].size());
      }
    }
  }
  if (order.empty()) return {};

  if (fiber_length <= 0.0) {
    // extent of the fiber elements along the mean fiber direction
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [a, b] : order) mean += (mesh.nodes.row(b) - mesh.nodes.row(a)).transpose().normalized();
    mean.normalize();
    double lo = 1e300, hi = -1e300;
    for (const auto& [a, b] : order)
      for (int n : {a, b}) {
        const double s = mesh.nodes.row(n).dot(mean);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    fiber_length = hi - lo;
  }
  const double pcsa = total_volume / fiber_length;

  std::vector<Fiber> fibers;
  for (const auto& key : order) {
    const double rest = (mesh.nodes.row(key.second) - mesh.nodes.row(key.first)).norm();
    const double f0 = split == ForceSplit::paper ? max_isometric_force / static_cast<double>(order.size())
                                                 : max_isometric_force * (served_volume[key] / rest) / pcsa;
    fibers.push_back({key.first, key.second, rest, f0});
  }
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

double FiberBundle::mean_length_norm(const Eigen::VectorXd& x) const {
  if (m_fibers.empty()) return 0.0;
  double sum = 0.0;
  for (const Fiber& f : m_fibers)
    sum += (node_position(x, f.node_b) - node_position(x, f.node_a)).norm() / f.rest_length;
  return sum / static_cast<double>(m_fibers.size());
}

}  // namespace myofem::muscle
