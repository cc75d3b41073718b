// Loading surfaces with assimp: the same unit cube written as OBJ, STL (ascii
// and binary), PLY (ascii and binary) and glTF 2.0 (.gltf with an embedded
// base64 buffer, and .glb) loads as one closed, outward, welded mesh of 8
// vertices and 12 triangles; meshes and glTF node transforms are merged; scale
// applies; and bad files give InputError naming the file.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "embed/surface_mesh.hpp"
#include "util/errors.hpp"

namespace embed = myofem::embed;
namespace fs = std::filesystem;

namespace {

// the unit cube [0, 1]^3: corners and its faces counter-clockwise from outside
const std::array<std::array<float, 3>, 8> cube_corners = {{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const std::array<std::array<int, 4>, 6> cube_quads = {{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

std::vector<std::array<int, 3>> cube_triangles() {
  std::vector<std::array<int, 3>> out;
  for (const auto& q : cube_quads) {
    out.push_back({q[0], q[1], q[2]});
    out.push_back({q[0], q[2], q[3]});
  }
  return out;
}

class SurfaceLoading : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::temp_directory_path() /
            ("myofem_surface_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(m_dir);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(m_dir, ignored);
  }

  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path path = m_dir / name;
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path.string();
  }

  fs::path m_dir;
};

double signed_volume(const embed::TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

// every directed edge once, and its reverse once: closed and consistently oriented
bool closed_and_oriented(const embed::TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (int t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) ++directed[{mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

void expect_unit_cube(const embed::TriangleMesh& mesh, const std::string& name) {
  SCOPED_TRACE(name);
  EXPECT_EQ(mesh.name, name);
  ASSERT_EQ(mesh.num_vertices(), 8);
  ASSERT_EQ(mesh.num_triangles(), 12);
  EXPECT_NEAR((mesh.vertices.colwise().minCoeff()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((mesh.vertices.colwise().maxCoeff() - Eigen::RowVector3d::Ones()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(signed_volume(mesh), 1.0, 1e-12);
  EXPECT_TRUE(closed_and_oriented(mesh));
}

std::string cube_obj() {
  std::ostringstream out;
  out << "# unit cube\no cube\n";
  for (const auto& c : cube_corners) out << "v " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  // per-corner normals would split vertices if the loader kept them
  out << "vn 0 0 -1\nvn 0 0 1\n";
  for (const auto& q : cube_quads) {
    out << 'f';
    for (const int v : q) out << ' ' << v + 1 << "//" << (q == cube_quads[1] ? 2 : 1);
    out << '\n';
  }
  return out.str();
}

Eigen::Vector3f triangle_normal(const std::array<int, 3>& t) {
  const Eigen::Vector3f a(cube_corners[t[0]].data());
  const Eigen::Vector3f b(cube_corners[t[1]].data());
  const Eigen::Vector3f c(cube_corners[t[2]].data());
  return (b - a).cross(c - a).normalized();
}

std::string cube_stl_ascii() {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& t : cube_triangles()) {
    const Eigen::Vector3f n = triangle_normal(t);
    out << " facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n  outer loop\n";
    for (const int v : t)
      out << "   vertex " << cube_corners[v][0] << ' ' << cube_corners[v][1] << ' '
          << cube_corners[v][2] << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid cube\n";
  return out.str();
}

template <class T>
void append_bytes(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string cube_stl_binary() {
  std::string out(80, ' ');
  out.replace(0, 12, "binary cube ");
  const auto triangles = cube_triangles();
  append_bytes(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    const Eigen::Vector3f n = triangle_normal(t);
    for (int k = 0; k < 3; ++k) append_bytes(out, n[k]);
    for (const int v : t)
      for (int k = 0; k < 3; ++k) append_bytes(out, cube_corners[v][k]);
    append_bytes(out, static_cast<std::uint16_t>(0));
  }
  return out;
}

std::string ply_header(const std::string& format) {
  return "ply\nformat " + format +
         " 1.0\ncomment unit cube\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string cube_ply_ascii() {
  std::ostringstream out;
  out << ply_header("ascii");
  for (const auto& c : cube_corners) out << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  for (const auto& q : cube_quads) out << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  return out.str();
}

std::string cube_ply_binary() {
  std::string out = ply_header("binary_little_endian");
  for (const auto& c : cube_corners)
    for (const float x : c) append_bytes(out, x);
  for (const auto& q : cube_quads) {
    append_bytes(out, static_cast<std::uint8_t>(4));
    for (const int v : q) append_bytes(out, static_cast<std::int32_t>(v));
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t group = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) group |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) group |= static_cast<std::uint8_t>(bytes[i + 2]);
    out += alphabet[(group >> 18) & 63];
    out += alphabet[(group >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(group >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[group & 63] : '=';
  }
  return out;
}

// the cube's binary buffer: 8 float positions, then 36 uint16 indices
std::string cube_gltf_buffer() {
  std::string out;
  for (const auto& c : cube_corners)
    for (const float x : c) append_bytes(out, x);
  for (const auto& t : cube_triangles())
    for (const int v : t) append_bytes(out, static_cast<std::uint16_t>(v));
  return out;
}

// glTF 2.0 JSON for the cube; `buffer` is the buffers entry; `nodes` the node list
std::string cube_gltf_json(const std::string& buffer, const std::string& nodes = R"([{"mesh": 0}])",
                           const std::string& scene_nodes = "[0]") {
  const std::size_t length = cube_gltf_buffer().size();
  std::ostringstream out;
  out << R"({"asset": {"version": "2.0", "generator": "myofem test"},)"
      << R"("scene": 0, "scenes": [{"nodes": )" << scene_nodes << "}],"
      << R"("nodes": )" << nodes << ","
      << R"("meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],)"
      << R"("buffers": [)" << buffer << "],"
      << R"("bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96, "target": 34962},)"
      << R"({"buffer": 0, "byteOffset": 96, "byteLength": )" << length - 96 << R"(, "target": 34963}],)"
      << R"("accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",)"
      << R"( "min": [0, 0, 0], "max": [1, 1, 1]},)"
      << R"({"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}]})";
  return out.str();
}

std::string data_uri_buffer() {
  const std::string bytes = cube_gltf_buffer();
  return R"({"byteLength": )" + std::to_string(bytes.size()) +
         R"(, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + "\"}";
}

std::string cube_glb() {
  std::string json = cube_gltf_json(R"({"byteLength": )" + std::to_string(cube_gltf_buffer().size()) + "}");
  while (json.size() % 4 != 0) json += ' ';
  std::string bin = cube_gltf_buffer();
  while (bin.size() % 4 != 0) bin += '\0';
  std::string out = "glTF";
  append_bytes(out, static_cast<std::uint32_t>(2));
  append_bytes(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  append_bytes(out, static_cast<std::uint32_t>(json.size()));
  append_bytes(out, static_cast<std::uint32_t>(0x4E4F534A));  // "JSON"
  out += json;
  append_bytes(out, static_cast<std::uint32_t>(bin.size()));
  append_bytes(out, static_cast<std::uint32_t>(0x004E4942));  // "BIN\0"
  out += bin;
  return out;
}

}  // namespace

TEST_F(SurfaceLoading, ObjWithQuads) {
  expect_unit_cube(embed::load_surface(write("cube.obj", cube_obj())), "cube.obj");
}

TEST_F(SurfaceLoading, StlAscii) {
  expect_unit_cube(embed::load_surface(write("cube.stl", cube_stl_ascii())), "cube.stl");
}

TEST_F(SurfaceLoading, StlBinary) {
  expect_unit_cube(embed::load_surface(write("cube_binary.stl", cube_stl_binary())), "cube_binary.stl");
}

TEST_F(SurfaceLoading, PlyAscii) {
  expect_unit_cube(embed::load_surface(write("cube.ply", cube_ply_ascii())), "cube.ply");
}

TEST_F(SurfaceLoading, PlyBinary) {
  expect_unit_cube(embed::load_surface(write("cube_binary.ply", cube_ply_binary())), "cube_binary.ply");
}

TEST_F(SurfaceLoading, GltfWithEmbeddedBuffer) {
  expect_unit_cube(embed::load_surface(write("cube.gltf", cube_gltf_json(data_uri_buffer()))), "cube.gltf");
}

TEST_F(SurfaceLoading, GltfBinary) {
  expect_unit_cube(embed::load_surface(write("cube.glb", cube_glb())), "cube.glb");
}

TEST_F(SurfaceLoading, GltfNodeTransformsAreAppliedAndInstancesMerged) {
  // the cube twice: once in place, once translated by (2, 0, 0) and scaled by 0.5
  const std::string nodes =
      R"([{"mesh": 0}, {"mesh": 0, "translation": [2, 0, 0], "scale": [0.5, 0.5, 0.5]}])";
  const auto mesh = embed::load_surface(
      write("two_cubes.gltf", cube_gltf_json(data_uri_buffer(), nodes, "[0, 1]")));
  ASSERT_EQ(mesh.num_vertices(), 16);
  ASSERT_EQ(mesh.num_triangles(), 24);
  EXPECT_NEAR(signed_volume(mesh), 1.0 + 0.125, 1e-12);
  EXPECT_NEAR(mesh.vertices.col(0).maxCoeff(), 2.5, 1e-12);
  EXPECT_TRUE(closed_and_oriented(mesh));
}

TEST_F(SurfaceLoading, ObjObjectsAreMergedInFileOrder) {
  // two tetrahedra as two objects; the second sits at x = 5
  const std::string obj =
      "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
      "o second\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n";
  const auto mesh = embed::load_surface(write("tetrahedra.obj", obj));
  ASSERT_EQ(mesh.num_vertices(), 8);
  ASSERT_EQ(mesh.num_triangles(), 8);
  EXPECT_NEAR(signed_volume(mesh), 2.0 / 6.0, 1e-12);
  EXPECT_TRUE(closed_and_oriented(mesh));
  // first object's vertices come first
  EXPECT_LT(mesh.vertices.topRows(4).col(0).maxCoeff(), 1.5);
  EXPECT_GT(mesh.vertices.bottomRows(4).col(0).minCoeff(), 4.5);
  // and loading twice gives the same order
  const auto again = embed::load_surface(write("tetrahedra.obj", obj));
  EXPECT_EQ(mesh.vertices, again.vertices);
  EXPECT_EQ(mesh.triangles, again.triangles);
}

TEST_F(SurfaceLoading, ScaleConvertsUnits) {
  const auto mesh = embed::load_surface(write("cube_mm.obj", cube_obj()), 0.1);
  EXPECT_NEAR(signed_volume(mesh), 1e-3, 1e-15);
  EXPECT_NEAR(mesh.vertices.maxCoeff(), 0.1, 1e-12);
  EXPECT_THROW(embed::load_surface(write("cube.obj", cube_obj()), 0.0), std::invalid_argument);
}

TEST_F(SurfaceLoading, MissingFileNamesTheFile) {
  const std::string path = (m_dir / "no_such_surface.obj").string();
  try {
    embed::load_surface(path);
    FAIL() << "expected InputError";
  } catch (const myofem::InputError& error) {
    EXPECT_EQ(error.where().file, path);
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
    EXPECT_NE(error.reason().find("cannot read"), std::string::npos) << error.what();
  }
}

TEST_F(SurfaceLoading, UnreadableFormatCarriesAssimpsMessage) {
  const std::string path = write("broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
  try {
    embed::load_surface(path);
    FAIL() << "expected InputError";
  } catch (const myofem::InputError& error) {
    EXPECT_EQ(error.where().file, path);
    EXPECT_NE(error.reason().find("assimp"), std::string::npos) << error.what();
  }
}

TEST_F(SurfaceLoading, UnknownFormatIsAnError) {
  const std::string path = write("notes.xyzzy", "not a mesh at all\n");
  EXPECT_THROW(embed::load_surface(path), myofem::InputError);
}

TEST_F(SurfaceLoading, FileWithoutTrianglesIsAnError) {
  const std::string path = write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  try {
    embed::load_surface(path);
    FAIL() << "expected InputError";
  } catch (const myofem::InputError& error) {
    EXPECT_EQ(error.where().file, path);
    EXPECT_NE(error.reason().find("no triangles"), std::string::npos) << error.what();
  }
}
