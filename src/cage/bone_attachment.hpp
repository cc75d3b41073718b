#pragma once
/// @file bone_attachment.hpp
/// Where a muscle holds on to a bone: the cage nodes within a distance of
/// the bone's surface, as muscles attach in production rigs. They become a
/// node set named after the bone, which the scene ties to the bone by stiff
/// tendons (the way the human gastrocnemius scene ties its back to the
/// crural fascia).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "embed/surface_mesh.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

struct BoneAttachment {
  std::string nset;          ///< the node set's name (node_set_name of the file)
  std::string file;          ///< the bone's surface file, as given
  double distance = 0.0;     ///< cm: nodes nearer than this to the bone's surface
  std::vector<int> nodes;    ///< node indices, ascending
  /// Unit: the mean of the directions from the nodes to their nearest bone
  /// points (the way the ties pull), or, where those cancel, from the nodes'
  /// centroid to the bone's nearest point.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double mean_gap = 0.0;     ///< cm, mean distance of the nodes to the bone
  double nearest = 0.0;      ///< cm, the nearest node's distance (also when none is within `distance`)
};

/// A node set name for a bone file: its stem, upper case, every character
/// other than a letter, digit or '_' replaced by '_', and '_' put before it
/// when it does not start with a letter; a name in `taken` gets "_2", "_3", ...
std::string node_set_name(const std::string& file, const std::vector<std::string>& taken);

/// The cage nodes within `distance` of the bone's surface (unsigned distance:
/// nodes inside the bone count too).
/// @param[in] cage the cage
/// @param[in] bone the bone's surface, cm
/// @param[in] distance cm, > 0
/// @param[in] nset, file the set's name and the bone's file (kept in the answer)
BoneAttachment attach_to_bone(const fem::Mesh& cage, const embed::TriangleMesh& bone, double distance,
                              const std::string& nset, const std::string& file);

}  // namespace myofem::cage
