#pragma once
/// @file scene.hpp
/// A scene as read from its TOML file: the mesh and everything the solvers
/// need to build the model. Plain data; loading validates every value and
/// reports problems with the scene file and line.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "fem/elastic_body.hpp"
#include "fem/mesh.hpp"

namespace myofem::scene {

/// A [[fixed]] node set: all three displacement components held at zero.
struct FixedSet {
  std::string nset;
  std::vector<int> nodes;  ///< node indices
};

/// A [[nodal_load]]: the same force on each node of a set.
struct NodalLoad {
  std::string nset;
  std::vector<int> nodes;  ///< node indices
  Eigen::Vector3d force;   ///< dyne per node
};

/// [damping]: Rayleigh damping C = mass * M + stiffness * K.
struct RayleighDamping {
  double mass = 0.0;       ///< 1/s
  double stiffness = 0.0;  ///< s
};

/// [simulation]: time span, output spacing and integrator tolerances.
struct SimulationSettings {
  double duration = 1.0;         ///< s
  double output_interval = 0.01; ///< s between CSV rows
  double rtol = 1e-6;
  double atol = 1e-8;            ///< cm and cm/s
  double max_step = 0.0;         ///< s, 0 = no limit
};

struct Scene {
  std::string file;  ///< the scene file as given
  fem::Mesh mesh;
  std::string material_model;  ///< "linear"
  fem::MaterialConstants material;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< cm/s^2
  std::vector<FixedSet> fixed;
  std::vector<NodalLoad> nodal_loads;
  RayleighDamping damping;
  SimulationSettings simulation;

  /// Full DOF indices of every fixed node's three components, sorted, unique.
  std::vector<int> fixed_dofs() const;
  /// Full-length vector of the nodal loads, dyne.
  Eigen::VectorXd nodal_force() const;
};

/// Reads and validates a scene. Throws InputError naming the file and line.
Scene load_scene(const std::string& path);

}  // namespace myofem::scene
