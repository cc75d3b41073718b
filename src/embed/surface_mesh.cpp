#include "embed/surface_mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace myofem::embed {

namespace {

// what assimp removes before welding: everything but positions and faces
constexpr int removed_components = aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                   aiComponent_COLORS | aiComponent_TEXCOORDS |
                                   aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                   aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS;

constexpr unsigned int import_flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                      aiProcess_PreTransformVertices | aiProcess_RemoveComponent;

/// aiMesh::mPrimitiveTypes as its faces say (what the post-processing trusts).
void set_primitive_types(aiMesh& mesh) {
  unsigned int types = 0;
  for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
    const unsigned int corners = mesh.mFaces[f].mNumIndices;
    types |= corners == 1   ? aiPrimitiveType_POINT
             : corners == 2 ? aiPrimitiveType_LINE
             : corners == 3 ? aiPrimitiveType_TRIANGLE
                            : aiPrimitiveType_POLYGON;
  }
  mesh.mPrimitiveTypes = types;
}

/// A PLY file (by its magic, which assimp reads it by too) must end its
/// header within its first 64 KiB: Debian's assimp loops without end on a
/// header whose end_header is garbled (found by fuzz_cage).
void require_ply_header_end(std::ifstream& file, const std::string& path) {
  std::string head(64 * 1024, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  if (head.size() < 3 || head.compare(0, 3, "ply") != 0) return;
  // a line that is the keyword (after spaces): "eend_header" hangs it too
  std::istringstream lines(head);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 10, "end_header") != 0) continue;
    const std::size_t after = start + 10;
    if (after == line.size() || std::isspace(static_cast<unsigned char>(line[after]))) return;
  }
  throw InputError(path, 0, "a PLY file whose header has no end_header line (in its first 64 KiB)");
}

}  // namespace

TriangleMesh load_surface(const std::string& path, double scale) {
  if (!(scale > 0.0)) throw std::invalid_argument("load_surface: scale must be > 0");

  // assimp's message for a missing file is vague; say it plainly
  {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
      throw InputError(path, 0, "cannot read the surface: it is a directory");
    if (const std::string why = not_a_regular_file(path); !why.empty())
      throw InputError(path, 0, "cannot read the surface: it " + why);
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, 0, "cannot read the surface file");
    require_ply_header_end(probe, path);
  }

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, removed_components);
  // read first, post-process after: a reader may mark a mesh of faces with
  // at most three corners as polygons, or give a face no corners (OFF, on
  // garbled faces), and Debian's assimp, built with its assertions, aborts on
  // either in triangulation; the types are recomputed from the faces
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene != nullptr) {
    for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh& mesh = *scene->mMeshes[m];
      // (triangulation asserts on these too)
      for (unsigned int f = 0; f < mesh.mNumFaces; ++f)
        if (mesh.mFaces[f].mNumIndices == 0) throw InputError(path, 0, "the surface has a face without corners");
      set_primitive_types(*scene->mMeshes[m]);
    }
    scene = importer.ApplyPostProcessing(import_flags);
  }
  if (scene == nullptr) {
    std::string message = importer.GetErrorString();
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
      message.pop_back();
    // what assimp says of a file of points or lines only
    if (message.find("No output meshes") != std::string::npos)
      throw InputError(path, 0, "the surface has no triangles (assimp: " + message + ")");
    throw InputError(path, 0, "assimp cannot import the surface: " + message);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0)
    throw InputError(path, 0, "assimp imported the surface incompletely");

  // count what will be kept: every vertex, and faces with three corners
  std::size_t num_vertices = 0;
  std::size_t num_triangles = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    num_vertices += mesh->mNumVertices;
    for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3) ++num_triangles;
  }
  if (num_triangles == 0) throw InputError(path, 0, "the surface has no triangles");

  // append the meshes in assimp's order, offsetting their indices
  TriangleMesh out;
  out.name = std::filesystem::path(path).filename().string();
  out.vertices.resize(static_cast<Eigen::Index>(num_vertices), 3);
  out.triangles.resize(static_cast<Eigen::Index>(num_triangles), 3);
  Eigen::Index vertex_row = 0;
  Eigen::Index triangle_row = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int offset = static_cast<int>(vertex_row);
    for (unsigned int v = 0; v < mesh->mNumVertices; ++v, ++vertex_row) {
      const aiVector3D& p = mesh->mVertices[v];
      out.vertices.row(vertex_row) << scale * p.x, scale * p.y, scale * p.z;
    }
    for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw InputError(path, 0, "a triangle of the surface refers to a missing vertex");
        out.triangles(triangle_row, k) = offset + static_cast<int>(face.mIndices[k]);
      }
      ++triangle_row;
    }
  }
  if (!out.vertices.allFinite())
    throw InputError(path, 0, "the surface has a vertex that is not a finite number");
  return out;
}

}  // namespace myofem::embed
