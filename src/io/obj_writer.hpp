#pragma once
/// @file obj_writer.hpp
/// Wavefront OBJ of triangle meshes, for Blender, Maya and Houdini: one
/// object holding every part, one group (`g`) per part, the parts' vertices
/// concatenated in order and written exactly as given (no merging, no
/// reordering), so that a point cache over the same vertices (PC2, MDD)
/// plays on the imported object. Coordinates as given (myofem: the scene's
/// world coordinates, cm); float precision, as point caches are float.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace myofem::io {

using FloatVertices = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
using IndexTriangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct ObjPart {
  std::string name;  ///< the group name (spaces become underscores)
  FloatVertices vertices;
  IndexTriangles triangles;  ///< 0-based into this part's vertices
};

/// Writes `o object_name`, then per part `g name`, its `v` lines and its `f`
/// lines (1-based, offset by the vertices of the parts before). Atomic.
void write_obj(const std::string& path, const std::string& object_name, const std::vector<ObjPart>& parts);

}  // namespace myofem::io
