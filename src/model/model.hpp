#pragma once
/// @file model.hpp
/// Builds the simulation model from a scene: the elastic body, its constant
/// operators, the fibers, tendons and activation. Built once; immutable.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "contact/contact_set.hpp"
#include "fem/elastic_body.hpp"
#include "contact/muscle_contact.hpp"
#include "model/jointed_muscle_system.hpp"
#include "model/multi_muscle_system.hpp"
#include "model/muscle_system.hpp"
#include "muscle/activation.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/tendon.hpp"
#include "rigid/hinged_body.hpp"
#include "scene/scene.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::model {

/// The [joint]: the hinged body and how the muscle drives it.
struct JointModel {
  std::string name;
  bool dynamic = false;
  rigid::HingedBody body;           ///< hinge, limits, insertion; mass and loads (dynamic)
  std::vector<int> nodes;           ///< the muscle's end (node indices)
  InsertionTendons tendons;  ///< dynamic: from each node to the insertion
  double initial_angle = 0.0;       ///< rad, dynamic
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< cm/s^2
  /// A scene of several muscles: each driving muscle's tendons, to its own
  /// insertion (`tendons` above is then empty; `nodes` are the first one's,
  /// of Scene::mesh).
  std::vector<MuscleInsertion> insertions;
};

struct Model {
  std::unique_ptr<fem::ElasticBody> body;            ///< owned; stable address for the system
  std::unique_ptr<ElasticOperators> operators;  ///< null when built for a summary
  std::optional<muscle::FiberBundle> fibers;
  muscle::TendonSet tendons;
  std::optional<muscle::Activation> activation;
  int measured_tendon = -1;   ///< tendon group whose reaction is the muscle force
  double max_isometric_force = 0.0;  ///< F0, dyne (0 without a muscle)
  std::optional<JointModel> joint;
  std::optional<scene::JointSpec> joint_spec;  ///< the scene's [joint], as read
  /// The [[collider]]s with their colliding nodes and embedded surface
  /// vertices (only the surfaces they name are embedded); null without colliders.
  std::shared_ptr<const contact::ContactSet> contact;
  /// [reduction], its cutoff resolved (Hz); none: the full model is integrated.
  std::optional<scene::ReductionSettings> reduction;
  /// With [reduction]: the constant loads one by one (gravity, each
  /// [[nodal_load]]): the reduced basis' static corrections.
  struct LoadCase {
    std::string name;
    Eigen::VectorXd force;  ///< free DOFs, dyne
  };
  std::vector<LoadCase> load_cases;
  /// With [reduction] basis_cache: where the basis is kept across runs, and
  /// the key of this model's (model/basis_key.hpp, model/kept_basis.hpp).
  struct BasisCacheFile {
    std::string path;
    std::uint64_t key = 0;
  };
  std::optional<BasisCacheFile> basis_cache;

  /// A scene of [[muscles]]: one model per muscle, built from it as a scene
  /// of its own (scene::muscle_scene), in the scene's order; the
  /// single-muscle parts above are then empty, but for the joint. Empty for
  /// the one muscle of [mesh].
  std::vector<Model> muscles;
  std::vector<std::string> muscle_names;
  std::vector<int> muscle_first_nodes;  ///< each muscle's first node in Scene::mesh
  /// [muscle_contact] between them (null without).
  std::shared_ptr<const contact::MuscleContact> muscle_contact;

  bool has_muscles() const { return !muscles.empty(); }
  /// Several muscles as one system, with their contact and a dynamic
  /// [joint]'s body (needs has_muscles()).
  MultiMuscleSystem muscles_system() const;
  /// The same, each muscle's activation held at `fraction` of its value at
  /// t = 0 (or of `activation`, for every muscle with fibers) and the loads
  /// (gravity, nodal loads, the body's gravity) scaled by `fraction`
  /// (statics; `scaled` keeps the scaled operators alive).
  MultiMuscleSystem muscles_system_at_rest(double fraction, std::vector<ElasticOperators>& scaled,
                                           std::optional<double> activation = std::nullopt) const;
  /// The same as muscles_system(), every muscle's activation held at `activation`.
  MultiMuscleSystem muscles_system_with_activation(double activation) const;

  /// The scene's activation a(t) (its dynamics included), 0 without a muscle.
  double activation_at(double time) const { return activation ? (*activation)(time) : 0.0; }

  /// The equations of motion (refers to body and operators), with contact.
  MuscleSystem system() const;
  /// The same with the activation replaced by a constant (statics).
  MuscleSystem system_with_activation(double activation) const;
  /// `muscle` (one of the above) with a dynamic [joint]'s hinged body and
  /// insertion tendons; needs joint->dynamic.
  JointedMuscleSystem jointed(MuscleSystem muscle) const;
};

/// What build_model makes.
enum class ModelParts {
  full,     ///< everything the solvers need
  summary,  ///< what `info` prints, checked as for `full`, without the
            ///< sparsity pattern and the operators (K, M, C, loads)
};

/// Throws InputError for a model that cannot be built (inverted element...),
/// the same for either ModelParts.
/// @param[in] end_time the last time activation dynamics are needed for, s
Model build_model(const scene::Scene& scene, double end_time, ModelParts parts = ModelParts::full);

}  // namespace myofem::model
