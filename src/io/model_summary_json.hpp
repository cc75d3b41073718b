#pragma once
/// @file model_summary_json.hpp
/// `myofem info`'s JSON: one member per line at the top, each collider and
/// the [joint] on a line of its own; angles in degrees, lengths in cm, masses
/// in g (the units in the key where they are not the scene's).

#include <string>

#include "io/json_value.hpp"
#include "model/model_summary.hpp"

namespace myofem::io {

/// The summary as a JSON object.
JsonValue model_summary_json(const model::ModelSummary& summary);

}  // namespace myofem::io
