#pragma once
/// @file muscles_commands.hpp
/// `info` and `static` for a scene of several muscles ([[muscles]]).

#include <ostream>
#include <string>

#include "model/model.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

/// The JSON of `info`: the scene's totals, then each muscle with its counts.
void write_muscles_info(const std::string& scene_path, const scene::Scene& scene, const model::Model& model,
                        std::ostream& out);

/// `static`: the muscles' equilibrium together (model::muscles_static_equilibrium);
/// the CSV gains a `muscle` column.
void run_muscles_static(const scene::Scene& scene, const model::Model& model, const std::string& csv_path,
                        std::ostream& log);

/// The scene an experiment runs on: `scene` itself, or in a scene of several
/// muscles the one `muscle` names as a scene of its own. Throws InputError
/// when a scene of several muscles names none (or an unknown one), or a
/// scene of one is given a name.
scene::Scene experiment_scene(scene::Scene scene, const std::string& muscle, const std::string& experiment);

}  // namespace myofem::app
