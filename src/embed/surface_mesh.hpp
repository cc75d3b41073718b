#pragma once
/// @file surface_mesh.hpp
/// A polygonal surface for rendering, as a plain triangle mesh, and its loader.
/// Any format assimp reads works (OBJ, STL ascii and binary, PLY, glTF 2.0
/// .gltf and .glb, ...); polygons are triangulated, every mesh of the file is
/// merged into one, node transforms are applied, and vertices at the same
/// position are welded.

#include <Eigen/Core>

#include <string>

namespace myofem::embed {

/// #vertices x 3 positions, cm.
using SurfaceVertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// #triangles x 3 vertex indices (0-based rows of SurfaceVertices),
/// counter-clockwise seen from outside for a closed surface.
using SurfaceTriangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// A triangle mesh in the scene's units.
struct TriangleMesh {
  /// #vertices x 3 positions, cm.
  SurfaceVertices vertices;
  /// #triangles x 3 vertex indices.
  SurfaceTriangles triangles;
  /// The file name the mesh came from (without its folder), for messages.
  std::string name;

  int num_vertices() const { return static_cast<int>(vertices.rows()); }
  int num_triangles() const { return static_cast<int>(triangles.rows()); }
};

/// Loads a surface with assimp (aiProcess_Triangulate |
/// aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices).
/// The meshes of the file are appended in the order assimp lists them, so the
/// vertex order is deterministic. Normals, texture coordinates and colours are
/// dropped before vertices are welded, so that a vertex is one position;
/// points and lines are skipped.
/// @param[in] path the file; its extension (or content) picks the format
/// @param[in] scale factor from the file's units to cm, > 0 (0.1 for a file in
///   mm)
/// @return the merged mesh, positions times `scale`
/// @throws InputError(path, 0, ...) when the file cannot be read, assimp
///   cannot import it (with assimp's message) or it holds no triangles
/// @throws std::invalid_argument when scale is not > 0
TriangleMesh load_surface(const std::string& path, double scale = 1.0);

}  // namespace myofem::embed
