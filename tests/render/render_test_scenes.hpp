#pragma once
// Scenes and helpers shared by the render tests: a red cube on the ground
// under one white key light, seen from the front right, and a small libpng
// reader (libpng's simplified API, which needs no setjmp) to check files.

#include <png.h>
#include <unistd.h>

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame.hpp"
#include "render/rgb_image.hpp"

namespace myofem::render::test {

inline const std::string shader_dir = MYOFEM_SOURCE_DIR "/shaders";

/// An axis-aligned box with outward per-face normals (24 vertices, 12 triangles).
inline SurfaceMesh make_box(const Eigen::Vector3f& low, const Eigen::Vector3f& high, const Eigen::Vector3f& color) {
  SurfaceMesh mesh;
  mesh.color = color;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = side == 1 ? 1.0f : -1.0f;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      for (int corner = 0; corner < 4; ++corner) {
        Eigen::Vector3f position;
        position[axis] = side == 1 ? high[axis] : low[axis];
        position[u] = (corner == 1 || corner == 2) ? high[u] : low[u];
        position[v] = corner >= 2 ? high[v] : low[v];
        mesh.positions.push_back(position);
        mesh.normals.push_back(normal);
      }
      // deliberately mixed winding: the renderer orients triangles by their normals
      mesh.triangles.insert(mesh.triangles.end(), {base, base + 1, base + 2, base, base + 3, base + 2});
    }
  }
  return mesh;
}

/// The key light's direction of travel in the cube scene.
inline const Eigen::Vector3d cube_light_direction{0.5, 0.7, -1.0};

/// A red cube of side 2 standing on the ground at the origin (z from 0 to 2),
/// lit by one white key light that casts its shadow toward +x +y.
inline Frame cube_frame() {
  Frame frame;
  frame.camera.eye = {12.0, -8.0, 8.0};
  frame.camera.target = {0.0, 0.0, 1.0};
  frame.camera.up = {0.0, 0.0, 1.0};
  Light key;
  key.direction = cube_light_direction;
  key.casts_shadow = true;
  frame.lights = {key};
  frame.meshes.push_back(make_box({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 2.0f}, {0.9f, 0.05f, 0.05f}));
  return frame;
}

/// The pixel of `image` where `point` projects (see project_to_pixel).
inline const std::uint8_t* pixel_at(const RgbImage& image, const Eigen::Vector2d& where) {
  const int x = static_cast<int>(where.x());
  const int y = static_cast<int>(where.y());
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) throw std::out_of_range("pixel outside the image");
  return image.at(x, y);
}

inline int brightness(const std::uint8_t* rgb) { return rgb[0] + rgb[1] + rgb[2]; }

/// Reads an 8-bit RGB PNG file; throws std::runtime_error when libpng cannot.
inline RgbImage read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) throw std::runtime_error("libpng: " + path);
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    png_image_free(&png);
    throw std::runtime_error("libpng: " + path);
  }
  return image;
}

/// A fresh, empty directory under the system's temporary directory, removed
/// with everything in it when the object goes.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& name)
      : m_path(std::filesystem::temp_directory_path() / ("myofem_render_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return m_path; }

 private:
  std::filesystem::path m_path;
};

/// A width x height image of a deterministic colour pattern (distinct per seed).
inline RgbImage pattern_image(int width, int height, int seed) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* rgb = image.pixels.data() + 3 * (static_cast<std::size_t>(y) * width + x);
      rgb[0] = static_cast<std::uint8_t>(x * 7 + seed * 31);
      rgb[1] = static_cast<std::uint8_t>(y * 5 + seed * 17);
      rgb[2] = static_cast<std::uint8_t>((x / 8 + y / 8) % 2 == 0 ? 40 + seed : 200 - seed);
    }
  }
  return image;
}

}  // namespace myofem::render::test
