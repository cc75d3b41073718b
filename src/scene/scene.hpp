#pragma once
/// @file scene.hpp
/// A scene as read from its TOML file: the mesh and everything the solvers
/// need to build the model, as typed settings. Plain data; loading validates
/// every value and reports problems with the scene file and line. Every
/// choice is an enum named after its scene key, with its words in
/// choices_of (util/choices.hpp); every setting has its one default here;
/// every struct lists its fields in visit_fields (util/settings_fields.hpp).

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "contact/penalty_law.hpp"
#include "contact/signed_distance.hpp"
#include "fem/elastic_body.hpp"
#include "fem/mesh.hpp"
#include "scene/movie_settings.hpp"
#include "muscle/tendon.hpp"
#include "scene/reduction_settings.hpp"
#include "util/choices.hpp"
#include "util/integrator_options.hpp"
#include "util/settings_fields.hpp"

namespace myofem::scene {

/// [material] model
enum class MaterialModel {
  linear,        ///< the paper's small-strain elasticity
  corotational,  ///< linear elasticity in each element's rotated frame
  neo_hookean,   ///< CalculiX's NEO HOOKE, total Lagrangian
};
constexpr auto choices_of(MaterialModel) {
  using M = MaterialModel;
  return Choices<M, 3>{{{{M::linear, "linear"}, {M::corotational, "corotational"}, {M::neo_hookean, "neo_hookean"}}}};
}

/// A [[fixed]] node set: all three displacement components held at zero.
struct FixedSet {
  std::string nset;
  std::vector<int> nodes;  ///< node indices (of Scene::mesh)
  int muscle = 0;          ///< which of Scene::muscles the set is of (0 with one muscle)
};
template <class S, class Visitor, if_settings<S, FixedSet> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("nset", s.nset, FieldRole::presentation);
  visit("nodes", s.nodes, FieldRole::trajectory);
  visit("muscle", s.muscle, FieldRole::derived);  // the nodes say it
}

/// Full DOF indices of every fixed node's three components, sorted, unique.
std::vector<int> fixed_dofs(const std::vector<FixedSet>& sets);

/// A [[nodal_load]]: the same force on each node of a set.
struct NodalLoad {
  std::string nset;
  std::vector<int> nodes;  ///< node indices (of Scene::mesh)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< dyne per node
  int muscle = 0;          ///< which of Scene::muscles the set is of
};
template <class S, class Visitor, if_settings<S, NodalLoad> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("nset", s.nset, FieldRole::presentation);
  visit("nodes", s.nodes, FieldRole::trajectory);
  visit("force", s.force, FieldRole::trajectory);
  visit("muscle", s.muscle, FieldRole::derived);
}

/// [damping]: Rayleigh damping C = mass * M + stiffness * K.
struct RayleighDamping {
  double mass = 0.0;       ///< 1/s
  double stiffness = 0.0;  ///< s
};
template <class S, class Visitor, if_settings<S, RayleighDamping> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("mass", s.mass, FieldRole::trajectory);
  visit("stiffness", s.stiffness, FieldRole::trajectory);
}

/// [simulation] mass_matrix
enum class MassMatrix {
  consistent,  ///< the elements' consistent mass
  lumped,      ///< HRZ-lumped, diagonal
};
constexpr auto choices_of(MassMatrix) {
  return Choices<MassMatrix, 2>{{{{MassMatrix::consistent, "consistent"}, {MassMatrix::lumped, "lumped"}}}};
}

/// [simulation]: the clip's time span and output spacing, the mass matrix,
/// and CVODE's options (method, linear_solver, tolerances, ...: the
/// integrator's own struct, handed to it as it is).
struct SimulationSettings {
  double duration = 1.0;          ///< s
  double output_interval = 0.01;  ///< s between CSV rows
  MassMatrix mass_matrix = MassMatrix::consistent;
  IntegratorOptions integrator;
};
/// The integrator's fields in place of `integrator`, mass_matrix after its
/// linear_solver: the order layout 3 of the fingerprint hashed them in.
template <class S, class Visitor, if_settings<S, SimulationSettings> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("duration", s.duration, FieldRole::trajectory);
  visit("output_interval", s.output_interval, FieldRole::presentation);
  visit_fields(s.integrator, [&](const char* name, auto& field, FieldRole role) {
    visit(name, field, role);
    if (std::string_view(name) == "linear_solver") visit("mass_matrix", s.mass_matrix, FieldRole::trajectory);
  });
}

/// [muscle] fiber_direction, as one of the elements' natural directions
enum class FiberDirection { xi = 0, eta = 1, zeta = 2 };
constexpr auto choices_of(FiberDirection) {
  using F = FiberDirection;
  return Choices<F, 3>{{{{F::xi, "xi"}, {F::eta, "eta"}, {F::zeta, "zeta"}}}};
}

/// [muscle] fiber_force_split: how F0 is divided among the fibers
/// (muscle::ForceSplit, in the same order).
enum class FiberForceSplit {
  series,         ///< one F0 per chain of fiber segments in series
  cross_section,  ///< each segment by the cross-section it serves
  paper,          ///< the paper's: F0 / #fibers each, half of it applied at each node
};
constexpr auto choices_of(FiberForceSplit) {
  using F = FiberForceSplit;
  return Choices<F, 3>{{{{F::series, "series"}, {F::cross_section, "cross_section"}, {F::paper, "paper"}}}};
}

/// [muscle]: the contractile fibers and their activation.
struct MuscleSpec {
  double max_isometric_force = 0.0;     ///< F0, dyne
  std::vector<int> elements;            ///< element indices carrying fibers
  FiberDirection fiber_direction = FiberDirection::zeta;
  /// fiber_direction as a world vector: each element's natural direction
  /// closest to it (muscle::natural_directions_along) instead
  std::optional<Eigen::Vector3d> fiber_axis;
  double fiber_length = 0.0;            ///< cm; 0 = the mesh's extent along the fibers
  FiberForceSplit fiber_force_split = FiberForceSplit::series;
  double max_shortening_velocity = 10.0;  ///< l0/s
  double pennation = 0.0;               ///< rad
  bool force_velocity = true;
  std::vector<double> activation_times{0.0};   ///< s
  std::vector<double> activation_values{0.0};  ///< a in [0, 1] (excitation with dynamics)
  bool activation_dynamics = false;
  double activation_time = 0.01;        ///< s
  double deactivation_time = 0.04;      ///< s
};
template <class S, class Visitor, if_settings<S, MuscleSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("max_isometric_force", s.max_isometric_force, R::trajectory);
  visit("elements", s.elements, R::trajectory);
  visit("fiber_direction", s.fiber_direction, R::trajectory);
  visit("fiber_axis", s.fiber_axis, R::trajectory_if_present);
  visit("fiber_length", s.fiber_length, R::trajectory);
  visit("fiber_force_split", s.fiber_force_split, R::trajectory);
  visit("max_shortening_velocity", s.max_shortening_velocity, R::trajectory);
  visit("pennation", s.pennation, R::trajectory);
  visit("force_velocity", s.force_velocity, R::trajectory);
  visit("activation_times", s.activation_times, R::trajectory);
  visit("activation_values", s.activation_values, R::trajectory);
  visit("activation_dynamics", s.activation_dynamics, R::trajectory);
  visit("activation_time", s.activation_time, R::trajectory);
  visit("deactivation_time", s.deactivation_time, R::trajectory);
}

/// A [[tendon]] group: one tendon from each node of a set to a world point.
struct TendonSpec {
  std::string name;
  std::vector<int> nodes;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit vector from a node toward its anchor
  double rest_length = 0.0;             ///< cm
  /// cm the node may move away from its anchor before the tendon pulls: the
  /// anchor lies rest_length - slack from the node at rest (fascia ties); a
  /// negative slack pre-stretches the tendon (a muscle under passive tension)
  double slack = 0.0;
  double max_force = 0.0;               ///< F0 of the whole group, dyne (split evenly)
  std::vector<double> motion_times{0.0};
  std::vector<Eigen::Vector3d> motion_offsets{Eigen::Vector3d::Zero()};  ///< cm
  bool measure = false;                 ///< its reaction is the whole-muscle force
  int muscle = 0;                       ///< which of Scene::muscles its nodes are of
  /// zeta of each tendon's node on its tendon (muscle/tendon.hpp)
  double damping_ratio = myofem::muscle::default_tendon_damping_ratio;
};
template <class S, class Visitor, if_settings<S, TendonSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("muscle", s.muscle, R::derived);
  visit("name", s.name, R::presentation);
  visit("nodes", s.nodes, R::trajectory);
  visit("direction", s.direction, R::trajectory);
  visit("rest_length", s.rest_length, R::trajectory);
  visit("slack", s.slack, R::added_later);
  visit("max_force", s.max_force, R::trajectory);
  visit("motion_times", s.motion_times, R::trajectory);
  visit("motion_offsets", s.motion_offsets, R::trajectory);
  visit("measure", s.measure, R::trajectory);
  visit("damping_ratio", s.damping_ratio, R::trajectory);
}

/// [quick_release]: the protocol of the quick-release experiment.
struct QuickReleaseSpec {
  double release_time = 0.3;       ///< s
  double shortening = 1.3;         ///< cm
  double release_duration = 1e-3;  ///< s
};
/// The experiment's protocol, not the clip's trajectory.
template <class S, class Visitor, if_settings<S, QuickReleaseSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("release_time", s.release_time, FieldRole::presentation);
  visit("shortening", s.shortening, FieldRole::presentation);
  visit("release_duration", s.release_duration, FieldRole::presentation);
}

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
  int muscle = 0;                      ///< embedded: which of Scene::muscles it rides on
};
/// Not in the fingerprint (a known gap: the vertices of a surface a
/// [[collider]] names do meet the colliders).
template <class S, class Visitor, if_settings<S, SurfaceSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("name", s.name, R::presentation);
  visit("file", s.file, R::presentation);
  visit("line", s.line, R::presentation);
  visit("color", s.color, R::presentation);
  visit("specular", s.specular, R::presentation);
  visit("embedded", s.embedded, R::presentation);
  visit("tolerance", s.tolerance, R::presentation);
  visit("scale", s.scale, R::presentation);
  visit("body", s.body, R::presentation);
  visit("muscle", s.muscle, R::presentation);
}

/// [joint] coupling
enum class Coupling {
  kinematic,  ///< the angle follows the muscle's end (inverse kinematics); the paper's Fig. 17
  dynamic,    ///< the angle is a state of the dynamics, the body tied to the muscle by tendons
};
constexpr auto choices_of(Coupling) {
  return Choices<Coupling, 2>{{{{Coupling::kinematic, "kinematic"}, {Coupling::dynamic, "dynamic"}}}};
}

/// A [[joint.tendons]] entry (scenes of several muscles): one muscle's
/// tendons to the jointed body, one from each node of its set to its own
/// insertion on the body.
struct JointTendonSpec {
  int muscle = 0;                       ///< index into Scene::muscles
  std::string nset;
  std::vector<int> nodes;               ///< node indices (of Scene::mesh)
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero();  ///< on the body at the rest angle, cm
  double max_force = 0.0;               ///< dyne, the whole group (default the muscle's F0)
  double rest_length = 0.0;             ///< cm; 0 = each node's rest distance to the insertion
  /// zeta of each node on its tendon (default the [joint]'s tendon_damping_ratio)
  double damping_ratio = myofem::muscle::default_tendon_damping_ratio;
};
template <class S, class Visitor, if_settings<S, JointTendonSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("muscle", s.muscle, R::trajectory);
  visit("nset", s.nset, R::presentation);
  visit("nodes", s.nodes, R::trajectory);
  visit("insertion", s.insertion, R::trajectory);
  visit("max_force", s.max_force, R::trajectory);
  visit("rest_length", s.rest_length, R::trajectory);
  visit("damping_ratio", s.damping_ratio, R::trajectory);
}

/// [joint]: a rigid body (the forearm) on a hinge that the muscle's end
/// moves. Points are given at the rest angle (the pose of the body's
/// surfaces in their files). coupling = "kinematic" (the paper's Fig. 17):
/// the angle follows the mean position of the nset's nodes by inverse
/// kinematics (the muscle's end is free). "dynamic": each node of the nset
/// is tied to the insertion by a tendon and the angle is a state of the
/// dynamics, with the body's mass, inertia and hand load.
struct JointSpec {
  std::string name = "forearm";                 ///< what [[surface]] body = ... refers to
  Coupling coupling = Coupling::kinematic;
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
  double tendon_damping_ratio = myofem::muscle::default_tendon_damping_ratio;  ///< zeta, as a [[tendon]]'s
  Eigen::Vector3d applied_force = Eigen::Vector3d::Zero();  ///< constant world force at the insertion, dyne
  /// Scenes of several muscles: each driving muscle's tendons ([[joint.tendons]]);
  /// insertion and nodes above are then the first entry's.
  std::vector<JointTendonSpec> tendons;
};
template <class S, class Visitor, if_settings<S, JointSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("name", s.name, R::presentation);
  visit("coupling", s.coupling, R::trajectory);
  visit("hinge", s.hinge, R::trajectory);
  visit("axis", s.axis, R::trajectory);
  visit("insertion", s.insertion, R::trajectory);
  visit("nodes", s.nodes, R::trajectory);
  visit("nset", s.nset, R::presentation);
  visit("rest_angle", s.rest_angle, R::trajectory);
  visit("initial_angle", s.initial_angle, R::trajectory);
  visit("min_angle", s.min_angle, R::trajectory);
  visit("max_angle", s.max_angle, R::trajectory);
  visit("mass", s.mass, R::trajectory);
  visit("hand", s.hand, R::trajectory);
  visit("center_of_mass", s.center_of_mass, R::trajectory);
  visit("inertia", s.inertia, R::trajectory);
  visit("hand_mass", s.hand_mass, R::trajectory);
  visit("damping", s.damping, R::trajectory);
  visit("limit_stiffness", s.limit_stiffness, R::trajectory);
  visit("tendon_rest_length", s.tendon_rest_length, R::trajectory);
  visit("tendon_max_force", s.tendon_max_force, R::trajectory);
  visit("tendon_damping_ratio", s.tendon_damping_ratio, R::trajectory);
  visit("applied_force", s.applied_force, R::trajectory);
  visit("tendons", s.tendons, R::added_later);
}

/// A [[collider]]: a rigid shape that nodes and embedded surface vertices
/// must not enter (penalty contact, see contact/penalty_law.hpp).
struct ColliderSpec {
  std::string name;                    ///< label for messages ("collider 1" when unnamed)
  int line = 0;                        ///< where it was declared
  /// The placed shape's signed distance, built (and checked) when the scene loads.
  std::shared_ptr<const contact::SignedDistance> distance;
  contact::PenaltyLaw law{0.0, 0.05};  ///< stiffness (dyne/cm per cm, required), margin (cm)
  double damping = 0.0;                ///< dyne s/cm, along the normal
  std::vector<int> nodes;              ///< node indices (of Scene::mesh) that collide
  std::vector<int> surfaces;           ///< indices into Scene::surfaces whose vertices collide
  int muscle = 0;                      ///< which of Scene::muscles collides with it
  int num_triangles = 0;               ///< of a mesh collider (0 for analytic shapes)
  /// Hash of the table and, for a mesh, of its placed triangles: what a
  /// trajectory cache must match (the distance object itself is opaque).
  std::uint64_t geometry_fingerprint = 0;
};
template <class S, class Visitor, if_settings<S, ColliderSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("geometry_fingerprint", s.geometry_fingerprint, R::trajectory);
  visit("name", s.name, R::presentation);
  visit("line", s.line, R::presentation);
  visit("distance", s.distance, R::derived);
  visit("law", s.law, R::trajectory);
  visit("damping", s.damping, R::trajectory);
  visit("nodes", s.nodes, R::trajectory);
  visit("surfaces", s.surfaces, R::trajectory);
  visit("num_triangles", s.num_triangles, R::derived);
  visit("muscle", s.muscle, R::derived);
}

/// [camera]. What is not given is chosen by render to frame the muscle over
/// the clip (app/camera_framing.hpp).
struct CameraSpec {
  std::optional<Eigen::Vector3d> eye;
  std::optional<Eigen::Vector3d> target;
  std::optional<Eigen::Vector3d> up;  ///< default: against gravity, else +y
  double fov_deg = 35.0;
  CameraMotion motion;  ///< orbit and follow
  int line = 0;  ///< of [camera] in the scene (0: no table)
};
template <class S, class Visitor, if_settings<S, CameraSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("eye", s.eye, FieldRole::presentation);
  visit("target", s.target, FieldRole::presentation);
  visit("up", s.up, FieldRole::presentation);
  visit("fov_deg", s.fov_deg, FieldRole::presentation);
  visit("motion", s.motion, FieldRole::presentation);
  visit("line", s.line, FieldRole::presentation);
}

/// [[light]]: a directional light.
struct LightSpec {
  Eigen::Vector3d direction{-0.4, -1.0, -0.3};  ///< the way the light travels
  Eigen::Vector3d color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  bool shadow = true;
};
template <class S, class Visitor, if_settings<S, LightSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  visit("direction", s.direction, FieldRole::presentation);
  visit("color", s.color, FieldRole::presentation);
  visit("intensity", s.intensity, FieldRole::presentation);
  visit("shadow", s.shadow, FieldRole::presentation);
}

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
  /// cm, along the up axis; default: at the lowest point of the surfaces
  /// and of the muscle over the clip
  std::optional<double> ground_height;
  Eigen::Vector3d ground_color{0.55, 0.55, 0.52};
  FieldSpec field;      ///< color_by and its colour bar
  OverlaySpec overlay;  ///< time, activation and a live plot
  ShadingSpec shading;  ///< fiber highlight, contact shadow
};
/// fps alone decides the trajectory (the frames' times); the rest is the look.
template <class S, class Visitor, if_settings<S, RenderSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("fps", s.fps, R::trajectory);
  visit("width", s.width, R::presentation);
  visit("height", s.height, R::presentation);
  visit("msaa", s.msaa, R::presentation);
  visit("arrows", s.arrows, R::presentation);
  visit("arrow_length", s.arrow_length, R::presentation);
  visit("arrow_scale", s.arrow_scale, R::presentation);
  visit("arrow_radius", s.arrow_radius, R::presentation);
  visit("arrow_color", s.arrow_color, R::presentation);
  visit("wireframe", s.wireframe, R::presentation);
  visit("wireframe_color", s.wireframe_color, R::presentation);
  visit("mesh_surface", s.mesh_surface, R::presentation);
  visit("mesh_color", s.mesh_color, R::presentation);
  visit("background", s.background, R::presentation);
  visit("ground", s.ground, R::presentation);
  visit("ground_height", s.ground_height, R::presentation);
  visit("ground_color", s.ground_color, R::presentation);
  visit("field", s.field, R::presentation);
  visit("overlay", s.overlay, R::presentation);
  visit("shading", s.shading, R::presentation);
}

/// One [[muscles]] entry: a muscle with a mesh, material and fibers of its
/// own. Scene::mesh is the union of the muscles' meshes, theirs in order:
/// muscle i's nodes and elements follow those of the muscles before it, so
/// every node index elsewhere in the scene (sets, tendons, colliders, the
/// joint) is one of Scene::mesh.
struct MuscleEntry {
  std::string name;                     ///< unique; what entries' muscle = ... names
  int line = 0;                         ///< where it was declared
  fem::Mesh mesh;                       ///< its own mesh, node and element sets
  int first_node = 0;                   ///< its first node in Scene::mesh
  int first_element = 0;                ///< its first element in Scene::mesh
  MaterialModel material_model = MaterialModel::linear;
  fem::MaterialConstants material{};
  std::optional<MuscleSpec> fibers;     ///< [muscles.fibers] (the [muscle] keys), elements its own
};
template <class S, class Visitor, if_settings<S, MuscleEntry> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("name", s.name, R::presentation);
  visit("line", s.line, R::presentation);
  visit("mesh", s.mesh, R::trajectory);
  visit("first_node", s.first_node, R::derived);
  visit("first_element", s.first_element, R::derived);
  visit("material_model", s.material_model, R::trajectory);
  visit("material", s.material, R::trajectory);
  visit("fibers", s.fibers, R::trajectory);
}

/// [muscle_contact]: the muscles keep out of each other (contact/muscle_contact.hpp).
struct MuscleContactSpec {
  contact::PenaltyLaw law{0.0, 0.05};   ///< stiffness (required), margin (cm)
  double damping = 0.0;                 ///< dyne s/cm, on the normal rate of approach
  double blend = -1.0;                  ///< cm the force turns over at creases; < 0: a tenth of the margin
  bool surfaces = true;                 ///< the embedded surfaces' vertices are kept out too
  int line = 0;
};
template <class S, class Visitor, if_settings<S, MuscleContactSpec> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("law", s.law, R::trajectory);
  visit("damping", s.damping, R::trajectory);
  visit("blend", s.blend, R::trajectory);
  visit("surfaces", s.surfaces, R::trajectory);
  visit("line", s.line, R::presentation);
}

struct Scene {
  std::string file;  ///< the scene file as given
  fem::Mesh mesh;
  MaterialModel material_model = MaterialModel::linear;
  fem::MaterialConstants material{};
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
  std::vector<CameraKey> camera_keys;  ///< [[camera_key]], in time order
  std::vector<LightSpec> lights;  ///< defaults to a key and a fill light when empty
  RenderSpec render;
  /// [reduction]: reduced dynamics (none: the full model)
  std::optional<ReductionSettings> reduction;
  /// Index into tendons of the group whose reaction is the muscle force (-1: none).
  int measured_tendon = -1;
  /// [[muscles]]: several muscles, mesh their union (above); empty for the
  /// one muscle of [mesh], [material] and [muscle].
  std::vector<MuscleEntry> muscles;
  std::optional<MuscleContactSpec> muscle_contact;

  /// Whether the scene names its muscles ([[muscles]]).
  bool has_muscles() const { return !muscles.empty(); }
  /// The index in `muscles` of the muscle called `name`, or -1.
  int find_muscle(const std::string& name) const;

  /// Full DOF indices of every fixed node's three components, sorted, unique.
  std::vector<int> fixed_dofs() const;
  /// Full-length vector of the nodal loads, dyne.
  Eigen::VectorXd nodal_force() const;
};

/// The fields in the order of the fingerprint (layout 3), the rest after.
template <class S, class Visitor, if_settings<S, Scene> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("file", s.file, R::presentation);
  visit("mesh", s.mesh, R::trajectory);
  visit("material_model", s.material_model, R::trajectory);
  visit("material", s.material, R::trajectory);
  visit("gravity", s.gravity, R::trajectory);
  visit("fixed", s.fixed, R::trajectory);
  visit("nodal_loads", s.nodal_loads, R::trajectory);
  visit("damping", s.damping, R::trajectory);
  visit("muscle", s.muscle, R::trajectory);
  visit("tendons", s.tendons, R::trajectory);
  visit("joint", s.joint, R::trajectory);
  visit("colliders", s.colliders, R::trajectory);
  visit("simulation", s.simulation, R::trajectory);
  visit("render", s.render, R::trajectory);
  visit("reduction", s.reduction, R::trajectory_if_present);  // after layout 3's fields: old caches match
  visit("quick_release", s.quick_release, R::presentation);
  visit("surfaces", s.surfaces, R::presentation);
  visit("camera", s.camera, R::presentation);
  visit("camera_keys", s.camera_keys, R::presentation);
  visit("lights", s.lights, R::presentation);
  visit("measured_tendon", s.measured_tendon, R::derived);
  visit("muscles", s.muscles, R::added_later);
  visit("muscle_contact", s.muscle_contact, R::added_later);
}

/// Reads and validates a scene. Throws InputError naming the file and line.
Scene load_scene(const std::string& path);

}  // namespace myofem::scene
