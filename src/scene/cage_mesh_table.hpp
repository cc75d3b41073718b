#pragma once
/// @file cage_mesh_table.hpp
/// [mesh] generator = "cage": the cage of a muscle surface (src/cage), made
/// as the scene loads and cached beside the scene (<scene>.cage.inp; in a
/// scene of several muscles one per caged muscle, <scene>.<muscle>.cage.inp).
///
///     [mesh]
///     generator = "cage"
///     surface = "muscle.obj"      # relative to the scene; any format assimp reads
///     unit = "mm"                 # mm, cm (default) or m
///     bricks = [2, 2, 6]          # across the width, the thickness, along; default from the shape
///     attach = [{ file = "humerus.stl", distance = 0.5 }]   # node sets per bone; distance in cm, optional

#include <filesystem>
#include <string>

#include "fem/mesh.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

/// Reads the cage keys of [mesh] and returns the (cached) cage. Warnings of
/// the caging go to stderr as `warning: <scene>:<line>: ...`.
/// @param[in] muscle the [[muscles]] entry's name, which names its cache
///   (empty for the single [mesh] of a one-muscle scene)
/// @throws InputError at the key's line for a bad value, a missing file or a
///   refused surface
fem::Mesh read_cage_mesh(TableReader& table, const std::filesystem::path& scene_dir, const std::string& muscle = "");

}  // namespace myofem::scene
