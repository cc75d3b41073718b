#pragma once
/// @file scene.hpp
/// A scene as read from its TOML file: the mesh and everything the solvers
/// need to build the model. Plain data; loading validates every value and
/// reports problems with the scene file and line.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/penalty_law.hpp"
#include "contact/signed_distance.hpp"
#include "fem/elastic_body.hpp"
#include "fem/mesh.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/tendon.hpp"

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
  long max_num_steps = 100000;   ///< internal steps allowed between two outputs
  std::string method = "bdf";    ///< "bdf" (stiff, Newton) or "adams" (non-stiff, fixed point)
  /// "reduced": our sparse n x n Newton solver through CVODE's linear-system
  /// interface; "reduced_embedded": the same as a matrix-embedded solver that
  /// decides its own refactorisations; "klu": CVODE's KLU sparse LU on the
  /// 2n first-order system; "dense": CVODE's own (small meshes)
  std::string linear_solver = "reduced";
  bool lumped_mass = false;      ///< mass_matrix = "lumped" (HRZ) instead of "consistent"
  double atol_velocity = 0.0;    ///< cm/s, 0 = atol (see IntegratorOptions)
  /// "symmetric" (default): Cholesky of the symmetric part when the tangents
  /// are not symmetric (force-velocity), or "exact": sparse LU of the exact
  /// matrix; see IntegratorOptions. Measured: the same steps and error,
  /// 23% less CPU at 4515 DOF.
  std::string newton_matrix = "symmetric";
  long max_steps_between_setups = 0;     ///< 0 = CVODE's 20
  long max_steps_between_jacobians = 0;  ///< 0 = CVODE's 51
  double max_gamma_change = 0.0;         ///< 0 = CVODE's 0.3
  int max_order = 0;                     ///< highest BDF/Adams order, 0 = CVODE's 5 / 12
  bool stability_limit_detection = false;  ///< CVODE's BDF stability limit detection
};

/// [muscle]: the contractile fibers and their activation.
struct MuscleSpec {
  double max_isometric_force = 0.0;     ///< F0, dyne
  std::vector<int> elements;            ///< element indices carrying fibers
  int fiber_direction = 2;              ///< natural direction: 0 xi, 1 eta, 2 zeta
  /// fiber_direction as a world vector: each element's natural direction
  /// closest to it (muscle::natural_directions_along) instead
  std::optional<Eigen::Vector3d> fiber_axis;
  double fiber_length = 0.0;            ///< cm; 0 = the mesh's extent along the fibers
  /// fiber_force_split: "series" (default), "cross_section" or "paper"
  muscle::ForceSplit force_split = muscle::ForceSplit::series;
  double max_shortening_velocity = 10.0;  ///< l0/s
  double pennation = 0.0;               ///< rad
  bool force_velocity = true;
  std::vector<double> activation_times{0.0};   ///< s
  std::vector<double> activation_values{0.0};  ///< a in [0, 1] (excitation with dynamics)
  bool activation_dynamics = false;
  double activation_time = 0.01;        ///< s
  double deactivation_time = 0.04;      ///< s
};

/// A [[tendon]] group: one tendon from each node of a set to a world point.
struct TendonSpec {
  std::string name;
  std::vector<int> nodes;
  Eigen::Vector3d direction;            ///< unit vector from a node toward its anchor
  double rest_length = 0.0;             ///< cm
  /// cm the node may move away from its anchor before the tendon pulls: the
  /// anchor lies rest_length - slack from the node at rest (fascia ties); a
  /// negative slack pre-stretches the tendon (a muscle under passive tension)
  double slack = 0.0;
  double max_force = 0.0;               ///< F0 of the whole group, dyne (split evenly)
  std::vector<double> motion_times{0.0};
  std::vector<Eigen::Vector3d> motion_offsets{Eigen::Vector3d::Zero()};  ///< cm
  bool measure = false;                 ///< its reaction is the whole-muscle force
  /// zeta of each tendon's node on its tendon (muscle/tendon.hpp)
  double damping_ratio = muscle::default_tendon_damping_ratio;
};

/// [quick_release]: the protocol of the quick-release experiment.
struct QuickReleaseSpec {
  double release_time = 0.3;       ///< s
  double shortening = 1.3;         ///< cm
  double release_duration = 1e-3;  ///< s
};

/// A [[surface]]: a polygon mesh drawn in the frames. Embedded surfaces ride
/// on the FEM mesh (free-form deformation); the others are fixed props.
struct SurfaceSpec {
  std::string name;                    ///< optional label; [[collider]] surfaces refer to it
  std::string file;                    ///< resolved path
  int line = 0;                        ///< where it was declared, for messages
  Eigen::Vector3d color{0.8, 0.3, 0.25};
  double specular = 0.25;
  bool embedded = true;
  double tolerance = 0.05;             ///< cm a vertex may lie outside the mesh
  double scale = 1.0;                  ///< file units to cm
  std::string body;                    ///< props only: rides on the [joint] of this name
};

/// [joint]: a rigid body (the forearm) on a hinge that the muscle's end
/// moves. Points are given at the rest angle (the pose of the body's
/// surfaces in their files). coupling = "kinematic" (the paper's Fig. 17):
/// the angle follows the mean position of the nset's nodes by inverse
/// kinematics (the muscle's end is free). "dynamic": each node of the nset
/// is tied to the insertion by a tendon and the angle is a state of the
/// dynamics, with the body's mass, inertia and hand load.
struct JointSpec {
  std::string name = "forearm";                 ///< what [[surface]] body = ... refers to
  bool dynamic = false;                         ///< coupling = "dynamic"
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero();  ///< cm
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit; positive rotation = flexion
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  ///< tendon insertion on the body, cm
  std::vector<int> nodes;                       ///< the muscle's end (node indices)
  std::string nset;
  double rest_angle = 0.0;                      ///< rad
  double initial_angle = 0.0;                   ///< rad (dynamic)
  double min_angle = -M_PI, max_angle = M_PI;   ///< rad
  // dynamic only
  double mass = 0.0;                            ///< g
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();  ///< cm
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< cm (default: mid hinge-hand)
  double inertia = 0.0;                         ///< g cm^2 about the axis; 0 = uniform rod + hand mass
  double hand_mass = 0.0;                       ///< g
  double damping = 0.0;                         ///< dyne cm s
  double limit_stiffness = 1e11;                ///< dyne cm / rad^2
  double tendon_rest_length = 0.0;              ///< cm; 0 = each node's rest distance to the insertion
  double tendon_max_force = 0.0;                ///< dyne, whole group (default the muscle's F0); 0 = no tendons
  double tendon_damping_ratio = muscle::default_tendon_damping_ratio;  ///< zeta, as a [[tendon]]'s
  Eigen::Vector3d applied_force = Eigen::Vector3d::Zero();  ///< constant world force at the insertion, dyne
};

/// A [[collider]]: a rigid shape that nodes and embedded surface vertices
/// must not enter (penalty contact, see contact/penalty_law.hpp).
struct ColliderSpec {
  std::string name;                    ///< label for messages ("collider 1" when unnamed)
  int line = 0;                        ///< where it was declared
  /// The placed shape's signed distance, built (and checked) when the scene loads.
  std::shared_ptr<const contact::SignedDistance> distance;
  contact::PenaltyLaw law;             ///< stiffness (dyne/cm per cm), margin (cm)
  double damping = 0.0;                ///< dyne s/cm, along the normal
  std::vector<int> nodes;              ///< node indices that collide
  std::vector<int> surfaces;           ///< indices into Scene::surfaces whose vertices collide
  int num_triangles = 0;               ///< of a mesh collider (0 for analytic shapes)
  /// Hash of the table and, for a mesh, of its placed triangles: what a
  /// trajectory cache must match (the distance object itself is opaque).
  std::uint64_t geometry_fingerprint = 0;
};

/// [camera]
/// [camera]. What is not given is chosen by render to frame the rest mesh and
/// surfaces (app/camera_framing.hpp).
struct CameraSpec {
  std::optional<Eigen::Vector3d> eye;
  std::optional<Eigen::Vector3d> target;
  std::optional<Eigen::Vector3d> up;  ///< default: against gravity, else +y
  double fov_deg = 35.0;
  int line = 0;  ///< of [camera] in the scene (0: no table)
};

/// [[light]]: a directional light.
struct LightSpec {
  Eigen::Vector3d direction{-0.4, -1.0, -0.3};  ///< the way the light travels
  Eigen::Vector3d color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  bool shadow = true;
};

/// [render]: frames.
struct RenderSpec {
  double fps = 30.0;
  int width = 1280;
  int height = 720;
  int msaa = 4;
  bool arrows = true;
  /// cm, when arrow_scale is 0; default: 0.15 of the rest geometry's bounding radius
  std::optional<double> arrow_length;
  double arrow_scale = 0.0;      ///< cm per dyne; > 0 scales arrows by force
  std::optional<double> arrow_radius;  ///< cm; default: 0.06 of the arrow length
  Eigen::Vector3d arrow_color{0.95, 0.85, 0.2};
  bool wireframe = false;
  Eigen::Vector3d wireframe_color{0.1, 0.1, 0.1};
  /// Draw the FEM mesh's outer faces, shaded; default: when no [[surface]]
  /// is embedded (else nothing would show the muscle).
  std::optional<bool> mesh_surface;
  Eigen::Vector3d mesh_color{0.78, 0.30, 0.26};
  Eigen::Vector3d background{0.62, 0.70, 0.80};
  bool ground = true;
  /// cm, along the up axis; default: below the rest mesh and surfaces
  std::optional<double> ground_height;
  Eigen::Vector3d ground_color{0.55, 0.55, 0.52};
};

struct Scene {
  std::string file;  ///< the scene file as given
  fem::Mesh mesh;
  std::string material_model;  ///< "linear", "corotational" or "neo_hookean"
  fem::MaterialConstants material;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< cm/s^2
  std::vector<FixedSet> fixed;
  std::vector<NodalLoad> nodal_loads;
  RayleighDamping damping;
  SimulationSettings simulation;
  std::optional<MuscleSpec> muscle;
  std::vector<TendonSpec> tendons;
  std::optional<QuickReleaseSpec> quick_release;
  std::optional<JointSpec> joint;
  std::vector<SurfaceSpec> surfaces;
  std::vector<ColliderSpec> colliders;
  CameraSpec camera;
  std::vector<LightSpec> lights;  ///< defaults to a key and a fill light when empty
  RenderSpec render;
  /// Index into tendons of the group whose reaction is the muscle force (-1: none).
  int measured_tendon = -1;

  /// Full DOF indices of every fixed node's three components, sorted, unique.
  std::vector<int> fixed_dofs() const;
  /// Full-length vector of the nodal loads, dyne.
  Eigen::VectorXd nodal_force() const;
};

/// Reads and validates a scene. Throws InputError naming the file and line.
Scene load_scene(const std::string& path);

}  // namespace myofem::scene
