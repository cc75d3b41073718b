// How long `myofem cage` takes on a 50,000-triangle surface (the issue's
// target: under a second): a procedural twisted, bent, tapered muscle of
// exactly 50,000 triangles, from its STL file (binary, as a scanner or
// BodyParts3D writes it: loading included) and from the loaded mesh (the
// caging alone); and, when ../shared/anatomy is found above the checkout
// (or MYOFEM_ANATOMY_DIR), the BodyParts3D lateral gastrocnemius, 49,104
// triangles in mm. Not part of ctest.
//   cmake --build build --target myofem_bench_cage
//   build/tools/myofem_bench_cage [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "cage/cage_builder.hpp"
#include "embed/surface_mesh.hpp"
#include "tests/cage/test_surfaces.hpp"

namespace {

namespace fs = std::filesystem;
using namespace myofem;

/// 250 rings of 100 points and two tips: 2 x 100 x 249 + 2 x 100 = 50,000 triangles.
embed::TriangleMesh muscle_50k() {
  return testing::tube_surface(
      [](double t) { return Eigen::Vector3d(11.2 * std::sin(0.9 * t), 0.0, 11.2 * (1.0 - std::cos(0.9 * t))); },
      [](double t) {
        const double profile = std::pow(std::sin(M_PI * t), 0.6);
        return testing::TubeSection{1.6 * profile, 0.9 * profile, 0.8 * t};
      },
      250, 100, Eigen::Vector3d::UnitY());
}

/// The mesh as a binary STL (float coordinates), written once.
std::string muscle_50k_stl() {
  static const std::string path = [] {
    const std::string file = (fs::temp_directory_path() / "myofem_bench_cage_50k.stl").string();
    const embed::TriangleMesh mesh = muscle_50k();
    aiScene scene;
    scene.mRootNode = new aiNode();
    scene.mRootNode->mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned int[1]{0};
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
    scene.mNumMeshes = 1;
    scene.mMeshes = new aiMesh*[1]{new aiMesh()};
    aiMesh* m = scene.mMeshes[0];
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mNumVertices = static_cast<unsigned>(mesh.num_vertices());
    m->mVertices = new aiVector3D[m->mNumVertices];
    for (int v = 0; v < mesh.num_vertices(); ++v)
      m->mVertices[v] = aiVector3D(float(mesh.vertices(v, 0)), float(mesh.vertices(v, 1)), float(mesh.vertices(v, 2)));
    m->mNumFaces = static_cast<unsigned>(mesh.num_triangles());
    m->mFaces = new aiFace[m->mNumFaces];
    for (int t = 0; t < mesh.num_triangles(); ++t) {
      m->mFaces[t].mNumIndices = 3;
      m->mFaces[t].mIndices = new unsigned int[3]{unsigned(mesh.triangles(t, 0)), unsigned(mesh.triangles(t, 1)),
                                                  unsigned(mesh.triangles(t, 2))};
    }
    Assimp::Exporter().Export(&scene, "stlb", file);
    return file;
  }();
  return path;
}

fs::path anatomy_dir() {
  if (const char* dir = std::getenv("MYOFEM_ANATOMY_DIR")) return dir;
  fs::path at = fs::absolute(MYOFEM_SOURCE_DIR);
  for (int up = 0; up < 4; ++up, at = at.parent_path())
    if (fs::exists(at / "shared/anatomy/bodyparts3d")) return at / "shared/anatomy/bodyparts3d";
  return {};
}

void report(benchmark::State& state, const cage::Cage& cage, const embed::TriangleMesh& surface) {
  state.counters["triangles"] = surface.num_triangles();
  state.counters["nodes"] = cage.mesh.num_nodes();
  state.counters["volume_ratio"] = cage.cage_volume / cage.surface_volume;
  state.counters["worst_sj"] = cage.worst_scaled_jacobian;
  state.counters["outside"] = cage.num_outside;
}

void cage_50k_from_file(benchmark::State& state) {
  const std::string file = muscle_50k_stl();
  for (auto _ : state) {
    const embed::TriangleMesh surface = embed::load_surface(file);
    const cage::Cage cage = cage::build_cage(surface, file);
    benchmark::DoNotOptimize(cage.mesh.nodes.data());
    state.PauseTiming();
    report(state, cage, surface);
    state.ResumeTiming();
  }
}

void cage_50k_loaded(benchmark::State& state) {
  const embed::TriangleMesh surface = embed::load_surface(muscle_50k_stl());
  for (auto _ : state) {
    const cage::Cage cage = cage::build_cage(surface, "muscle_50k.stl");
    benchmark::DoNotOptimize(cage.mesh.nodes.data());
    state.PauseTiming();
    report(state, cage, surface);
    state.ResumeTiming();
  }
}

void cage_gastrocnemius_from_file(benchmark::State& state) {
  const fs::path dir = anatomy_dir();
  if (dir.empty()) {
    state.SkipWithError("no shared/anatomy/bodyparts3d above the checkout (set MYOFEM_ANATOMY_DIR)");
    return;
  }
  const std::string file = (dir / "FMA45960.stl").string();
  for (auto _ : state) {
    const embed::TriangleMesh surface = embed::load_surface(file, 0.1);
    const cage::Cage cage = cage::build_cage(surface, file);
    benchmark::DoNotOptimize(cage.mesh.nodes.data());
    state.PauseTiming();
    report(state, cage, surface);
    state.ResumeTiming();
  }
}

}  // namespace

BENCHMARK(cage_50k_from_file)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cage_50k_loaded)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(cage_gastrocnemius_from_file)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
