#pragma once
/// @file table_readers.hpp
/// One reader per scene table: each reads its table's keys into the table's
/// typed settings (scene.hpp), checking every value and failing at the key's
/// line. A key a reader does not take is left unread, for the caller's
/// TableReader::finish() to reject. load_scene calls them in the order a
/// table may refer to another (the mesh before its node sets, the joint
/// before the surfaces riding on it, the surfaces before the colliders).

#include <filesystem>

#include "scene/scene.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

/// [mesh]: an .inp deck (file, relative to the scene), generator = "box", or
/// generator = "cage" (cage_mesh_table.hpp; `muscle` names a [[muscles]]
/// entry's cage cache).
fem::Mesh read_mesh(TableReader& table, const std::filesystem::path& scene_dir, const std::string& muscle = "");

/// [material]: the model and its constants.
void read_material(TableReader& table, MaterialModel& model, fem::MaterialConstants& constants);

/// [gravity]: the acceleration, cm/s^2.
Eigen::Vector3d read_gravity(TableReader& table);
/// A [[fixed]] node set; `scene` holds the mesh (and the [[muscles]]).
FixedSet read_fixed(TableReader& table, const Scene& scene);
/// A [[nodal_load]].
NodalLoad read_nodal_load(TableReader& table, const Scene& scene);
/// [damping]: Rayleigh damping.
RayleighDamping read_damping(TableReader& table);

/// [simulation]: the span, the output spacing, the mass matrix and CVODE's options.
SimulationSettings read_simulation(TableReader& table);

/// [muscle]: the fibers and their activation.
MuscleSpec read_muscle(TableReader& table, const fem::Mesh& mesh);
/// A [[tendon]] group; its max_force defaults to its muscle's F0.
TendonSpec read_tendon(TableReader& table, const Scene& scene);
/// [quick_release]: the experiment's protocol, which must end within `duration`, s.
QuickReleaseSpec read_quick_release(TableReader& table, double duration);

/// [joint]: the hinged body the muscle moves (its tendons' F0 defaults to the
/// muscle's); in a scene of [[muscles]], the body the [[joint.tendons]] drive.
JointSpec read_joint(TableReader& table, const Scene& scene);

/// A [[muscles]] entry: its name, [muscles.mesh], [muscles.material] and
/// [muscles.fibers]; `scene` holds the entries read before it.
MuscleEntry read_muscle_entry(TableReader& table, const std::filesystem::path& scene_dir, const Scene& scene);
/// The union of the muscles' meshes, theirs in order (first_node and
/// first_element set in each entry): node and element sets qualified by the
/// muscle's name ("BICEPS.ORIGIN"), each muscle's nodes as the set of its name.
fem::Mesh union_of_muscles(std::vector<MuscleEntry>& muscles);
/// [muscle_contact]: how the muscles keep out of each other.
MuscleContactSpec read_muscle_contact(TableReader& table);

/// A [[surface]]; `scene` holds the surfaces read before it and the [joint].
SurfaceSpec read_surface(TableReader& table, const std::filesystem::path& scene_dir, const Scene& scene);
/// A [[collider]], its shape placed and checked; `scene` holds the mesh and the surfaces.
ColliderSpec read_collider(TableReader& table, const Scene& scene, const std::filesystem::path& scene_dir);

/// [reduction]: reduced dynamics.
/// @param[in] linear_solver [simulation]'s: a reduced model takes `reduced` or `dense` only
ReductionSettings read_reduction(TableReader& table, IntegratorOptions::LinearSolver linear_solver);

/// [camera], [[light]] and [render]: the look of the frames.
CameraSpec read_camera(TableReader& table);
LightSpec read_light(TableReader& table);
RenderSpec read_render(TableReader& table);

}  // namespace myofem::scene
