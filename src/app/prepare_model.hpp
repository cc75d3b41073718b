#pragma once
/// @file prepare_model.hpp
/// The opening every command shares, in this order: its outputs checked
/// writable (a long run does not end in "cannot write"), the scene loaded,
/// the command's own checks of it (a node set, a cache, an image size), a
/// [muscle] and two [[tendon]] groups required where the command needs
/// them, the process relaunched on huge pages when the model is large, and
/// the model built.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

/// What one command needs before its work starts.
struct Opening {
  std::string scene_path;
  /// Files the command will write (empty entries are skipped).
  std::vector<std::string> outputs;
  /// The command's checks and overrides on the loaded scene, before anything
  /// heavy: throw InputError to stop. May be empty.
  std::function<void(scene::Scene&)> check_scene;
  /// The command's name when it needs a [muscle] and two [[tendon]] groups
  /// (the bone's and the clamp's), for the message; empty when it does not.
  std::string needs_muscle_and_tendons;
  /// Relaunch with malloc on huge pages when the mesh is large (relaunch_if_large).
  bool relaunch = true;
  /// Build the model, with activation dynamics through the time (s) this
  /// gives for the loaded scene (at_start, through_duration); empty: no model.
  std::function<double(const scene::Scene&)> model_until;
  model::ModelParts parts = model::ModelParts::full;
};

/// Opening::model_until for a command at t = 0 (statics, info).
inline double at_start(const scene::Scene&) { return 0.0; }
/// Opening::model_until for a command that integrates the scene's [simulation] duration.
inline double through_duration(const scene::Scene& scene) { return scene.simulation.duration; }

struct Prepared {
  scene::Scene scene;
  std::optional<model::Model> model;  ///< built when Opening::model_until is set
};

/// Throws InputError for an unwritable output or bad input, SolverError where the model cannot be built.
Prepared prepare_model(const Opening& opening);

/// The model of `prepared` (which must have one).
inline const model::Model& model_of(const Prepared& prepared) { return *prepared.model; }

}  // namespace myofem::app
