#include "cage/bone_attachment.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "contact/triangle_bvh.hpp"

namespace myofem::cage {

std::string node_set_name(const std::string& file, const std::vector<std::string>& taken) {
  std::string name = std::filesystem::path(file).stem().string();
  for (char& c : name) {
    const auto u = static_cast<unsigned char>(c);
    c = std::isalnum(u) ? static_cast<char>(std::toupper(u)) : '_';
  }
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name = "_" + name;
  std::string unique = name;
  for (int k = 2; std::find(taken.begin(), taken.end(), unique) != taken.end(); ++k) unique = name + "_" + std::to_string(k);
  return unique;
}

BoneAttachment attach_to_bone(const fem::Mesh& cage, const embed::TriangleMesh& bone, double distance,
                              const std::string& nset, const std::string& file) {
  BoneAttachment out;
  out.nset = nset;
  out.file = file;
  out.distance = distance;
  const contact::TriangleBvh tree(bone.vertices, bone.triangles);
  Eigen::Vector3d directions = Eigen::Vector3d::Zero(), node_sum = Eigen::Vector3d::Zero(), bone_sum = Eigen::Vector3d::Zero();
  out.nearest = INFINITY;
  for (int n = 0; n < cage.num_nodes(); ++n) {
    const Eigen::Vector3d x = cage.nodes.row(n).transpose();
    const contact::ClosestTriangle closest = tree.closest(x);
    const double d = std::sqrt(closest.squared_distance);
    out.nearest = std::min(out.nearest, d);
    if (!(d <= distance)) continue;
    out.nodes.push_back(n);
    out.mean_gap += d;
    if (d > 0.0) directions += (closest.closest.point - x) / d;
    node_sum += x;
    bone_sum += closest.closest.point;
  }
  if (out.nodes.empty()) return out;
  const double count = static_cast<double>(out.nodes.size());
  out.mean_gap /= count;
  if (directions.norm() > 0.25 * count) {
    out.direction = directions.normalized();
  } else {
    const Eigen::Vector3d toward = bone_sum / count - node_sum / count;
    if (toward.norm() > 1e-12 * (1.0 + node_sum.norm() / count)) out.direction = toward.normalized();
    else if (directions.norm() > 0.0) out.direction = directions.normalized();
  }
  return out;
}

}  // namespace myofem::cage
