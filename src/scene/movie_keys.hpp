#pragma once
/// @file movie_keys.hpp
/// Reads the movie's keys (movie_settings.hpp) from their tables: the
/// [camera] moves, the [[camera_key]] list and the [render] keys of the
/// field, the overlay and the shading. Each takes the table's reader, so an
/// unknown key still fails at finish().

#include <toml++/toml.h>

#include <vector>

#include "fem/mesh.hpp"
#include "scene/movie_settings.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

/// orbit_deg_per_s, follow, follow_time_constant of [camera].
CameraMotion read_camera_motion(TableReader& camera);

/// Every [[camera_key]] of the scene (times >= 0 and increasing).
std::vector<CameraKey> read_camera_keys(TableReader& top, const std::string& file);

/// color_by, color_map, color_range, color_bar of [render].
FieldSpec read_field(TableReader& render);
/// overlay, overlay_plot, overlay_nset of [render] (the nset checked against the mesh).
OverlaySpec read_overlay(TableReader& render, const fem::Mesh& mesh);
/// fiber_highlight, contact_shadow of [render].
ShadingSpec read_shading(TableReader& render);

}  // namespace myofem::scene
