#pragma once
/// @file basis_key.hpp
/// The key of a scene's reduced basis ([reduction], model/reduced_model.hpp):
/// a hash of exactly what decides the basis, so that a basis kept from an
/// earlier run (model/kept_basis.hpp) is used only for the same one.
///
/// In it: the model as the trajectory fingerprint hashes it (the mesh, the
/// materials, gravity, fixed sets, nodal loads, damping, the mass matrix,
/// the fibers, tendons, [joint], colliders, [[muscles]] and their contact;
/// scene/scene_fingerprint.hpp), the vertices of the surfaces a collider
/// names (their files' bytes, scale and tolerance), every [reduction] key
/// (cutoff_hz by its value, its default from [render] fps, and only where it
/// is used: with `modes` absent or damp_fast_modes), and the basis
/// algorithm's version. The loading enters by its state at t = 0, where the
/// equilibrium, the modes, the corrections and the cubature's samples are
/// taken: each muscle's activation and each tendon's anchor offset there.
/// With training_duration the training run's inputs too: those schedules
/// over its window (their knots before its end and their value there), and
/// with activation dynamics the whole excitation and the clip's duration
/// (the dynamics' grid spans the clip). Not in it: the duration otherwise,
/// the integrator's settings (the build runs none of the scene's; the
/// training run has its own), the output interval, the camera, lights,
/// surfaces and the rest of [render].

#include <cstdint>

#include "scene/scene.hpp"

namespace myofem::model {

/// Bumped whenever a change to the basis build (reduced_model, the
/// cubature's samples and fit, the training run, the equilibrium, the
/// eigen-solve) would give another basis for the same scene, so that kept
/// bases are rebuilt.
inline constexpr int basis_algorithm_version = 2;  // 2: the equilibrium steps with slack tendons floored

/// FNV-1a-64 of the above. Needs scene.reduction.
/// @throws InputError when a collider's surface file cannot be read
std::uint64_t basis_key(const scene::Scene& scene);

}  // namespace myofem::model
