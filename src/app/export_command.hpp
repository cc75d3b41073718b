#pragma once
/// @file export_command.hpp
/// `myofem export SCENE --from-cache C [--obj F.obj] [--pc2 F.pc2] [--mdd F.mdd] [--vtu DIR]`:
/// a cached clip in the formats other tools read.

#include <ostream>
#include <string>

namespace myofem::app {

struct ExportRequest {
  std::string scene_path;
  std::string from_cache;  ///< trajectory cache of the scene (required)
  std::string obj;         ///< rest surfaces, one object, one group per [[surface]]
  std::string pc2;         ///< their vertices at every frame, PC2 (little-endian)
  std::string mdd;         ///< the same as MDD (big-endian)
  std::string vtu_dir;     ///< ParaView series: DIR/<scene>.pvd and DIR/<scene>_NNNN.vtu
};

/// The surfaces' vertices, in [[surface]] order and each surface's own
/// vertex order, concatenated: OBJ, PC2 and MDD all list them so. Sample k of
/// the point caches is clip frame k (PC2 start frame 0, sample rate 1; MDD
/// times in seconds). The .vtu files hold the FEM mesh at the frame (points
/// X + u) with point data displacement, velocity, nodal_force and the fibers
/// as lines with cell data fiber_force and activation (0 on the hexahedra).
/// Throws InputError when the cache does not match or an output cannot be written.
void run_export(const ExportRequest& request, std::ostream& log);

}  // namespace myofem::app
