#pragma once
/// @file muscle_scene.hpp
/// One muscle of a scene of several, as a scene of its own: its mesh,
/// material and fibers, and the entries that name it ([[fixed]],
/// [[nodal_load]], [[tendon]], embedded [[surface]]s, [[collider]]s) with
/// their nodes renumbered to its mesh; the scene-wide tables (gravity,
/// damping, simulation, the look) as they are. No [joint] and no
/// [muscle_contact]: those couple the muscles. What the model builds each
/// muscle from, and what an experiment (--muscle NAME) runs on.

#include "scene/scene.hpp"

namespace myofem::scene {

/// @param[in] scene a scene of [[muscles]]; @param[in] muscle an index into its muscles
/// Its measured tendon group is the one it marks `measure`, else its last.
Scene muscle_scene(const Scene& scene, int muscle);

}  // namespace myofem::scene
