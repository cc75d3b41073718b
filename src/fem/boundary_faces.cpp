#include "fem/boundary_faces.hpp"

#include <algorithm>
#include <map>

namespace myofem::fem {

std::vector<BoundaryFace> boundary_faces(const Mesh& mesh) {
  using Corners = std::array<int, 4>;
  auto corners_of = [&](int element, int face) {
    Corners corners;
    for (int i = 0; i < 4; ++i) corners[i] = mesh.elements(element, hex20::faces[face][i]);
    std::sort(corners.begin(), corners.end());
    return corners;
  };
  std::map<Corners, int> uses;
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int f = 0; f < hex20::num_faces; ++f) ++uses[corners_of(e, f)];

  std::vector<BoundaryFace> faces;
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int f = 0; f < hex20::num_faces; ++f) {
      if (uses[corners_of(e, f)] != 1) continue;
      BoundaryFace face;
      for (int i = 0; i < hex20::num_face_nodes; ++i) face[i] = mesh.elements(e, hex20::faces[f][i]);
      faces.push_back(face);
    }
  return faces;
}

std::vector<int> boundary_triangles(const std::vector<BoundaryFace>& faces) {
  std::vector<int> triangles;
  triangles.reserve(faces.size() * 18);
  for (const BoundaryFace& face : faces) {
    auto corner = [&](int i) { return face[i % 4]; };
    auto mid = [&](int i) { return face[4 + (i + 4) % 4]; };  // between corners i and i + 1
    for (int i = 0; i < 4; ++i) triangles.insert(triangles.end(), {corner(i), mid(i), mid(i - 1)});
    triangles.insert(triangles.end(), {mid(0), mid(1), mid(2), mid(0), mid(2), mid(3)});
  }
  return triangles;
}

}  // namespace myofem::fem
