// `myofem export` through the real command, checked by the real programs:
// Blender imports the OBJ and plays the PC2 and the MDD through its own Mesh
// Cache modifier; VTK's own XML reader reads every .vtu of the ParaView
// series. Their numbers are compared with values computed here from the
// trajectory cache (read by io::read_trajectory_cache) and the scene's
// surfaces embedded afresh, and with `simulate --csv --nset ALL`, a separate
// run that never touches the cache or the writers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/hex20.hpp"
#include "io/trajectory_cache.hpp"
#include "model/model.hpp"
#include "run_command.hpp"
#include "scene/scene.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using namespace myofem;
using myofem::testing::quoted;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

struct Exported {
  std::shared_ptr<myofem::testing::ScratchDir> scratch;
  fs::path dir, scene, cache, obj, pc2, mdd, vtu;
  std::string error;  // non-empty when setting up failed
};

/// Simulates the short clip into a cache and exports what `outputs` asks
/// for, in a directory of the test's own (ctest runs the tests in parallel).
Exported exported(const std::string& outputs) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return [&] {
    Exported x;
    x.scratch = std::make_shared<myofem::testing::ScratchDir>("exports_" + test);
    x.dir = x.scratch->path();
    x.scene = myofem::testing::short_scene(x.dir, "short clip.toml");  // a space: names are quoted everywhere
    x.cache = x.dir / "clip.cache";
    x.obj = x.dir / "clip.obj";
    x.pc2 = x.dir / "clip.pc2";
    x.mdd = x.dir / "clip.mdd";
    x.vtu = x.dir / "series";
    const auto sim = run_myofem("simulate " + quoted(x.scene) + " --cache " + quoted(x.cache), ::testing::TempDir());
    if (sim.exit_code != 0) return x.error = "simulate: " + sim.err, x;
    std::string args;
    if (outputs.find("obj") != std::string::npos) args += " --obj " + quoted(x.obj) + " --pc2 " + quoted(x.pc2) + " --mdd " + quoted(x.mdd);
    if (outputs.find("vtu") != std::string::npos) args += " --vtu " + quoted(x.vtu);
    if (args.empty()) return x;
    const auto r = run_myofem("export " + quoted(x.scene) + " --from-cache " + quoted(x.cache) + args, ::testing::TempDir());
    if (r.exit_code != 0) x.error = "export: " + r.err;
    return x;
  }();
}

/// Our surface vertices at clip frame k: every [[surface]] in order, the
/// embedded ones deformed by the cached node positions.
std::vector<Eigen::Vector3d> reference_vertices(const scene::Scene& scene, const io::TrajectoryCache& cache, int k) {
  const auto& mesh = scene.mesh;
  embed::SurfaceVertices nodes(mesh.num_nodes(), 3);
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int d = 0; d < 3; ++d) nodes(n, d) = mesh.nodes(n, d) + cache.frames[k].displacement[3 * n + d];
  std::vector<Eigen::Vector3d> out;
  for (const auto& spec : scene.surfaces) {
    const embed::TriangleMesh surface = embed::load_surface(spec.file, spec.scale);
    const embed::SurfaceVertices v =
        spec.embedded ? embed::SurfaceVertices(embed::SurfaceEmbedding::embed(mesh, surface, spec.tolerance, spec.file).deform(nodes))
                      : surface.vertices;
    for (Eigen::Index i = 0; i < v.rows(); ++i) out.emplace_back(v.row(i).transpose());
  }
  return out;
}

bool have_blender() { return std::system("command -v blender >/dev/null 2>&1") == 0; }
bool have_python_vtk() { return std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") == 0; }

}  // namespace

TEST(Exports, BlenderPlaysThePc2AndTheMddOnTheObj) {
  const Exported x = exported("obj");
  ASSERT_TRUE(x.error.empty()) << x.error;
  if (!have_blender()) GTEST_SKIP() << "blender is not installed (apt-get install blender): the PC2/MDD check needs it";
  const fs::path out = x.dir / "blender.txt";
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tests/app/blender_point_caches.py";
  const std::vector<int> frames = {30, 90};
  std::string command = "blender -b --factory-startup --python " + quoted(fs::path(script)) + " -- " + quoted(x.obj) + " " +
                        quoted(fs::absolute(x.pc2)) + " " + quoted(fs::absolute(x.mdd)) + " " + quoted(out);
  for (int f : frames) command += " " + std::to_string(f);
  ASSERT_EQ(std::system((command + " >" + quoted(x.dir / "blender.log") + " 2>&1").c_str()), 0)
      << read_text((x.dir / "blender.log").string());

  const scene::Scene scene = scene::load_scene(x.scene.string());
  const io::TrajectoryCache cache = io::read_trajectory_cache(x.cache.string());
  std::map<int, std::vector<Eigen::Vector3d>> ours;
  for (int f : frames) ours[f] = reference_vertices(scene, cache, f);
  const std::size_t num_vertices = ours[frames[0]].size();
  double moved = 0.0;
  for (std::size_t i = 0; i < num_vertices; ++i) moved = std::max(moved, (ours[frames[0]][i] - ours[frames[1]][i]).norm());
  EXPECT_GT(moved, 1e-3) << "the two frames must differ, or the check proves little";

  // variant format frame -> vertex -> position, as Blender evaluated it
  std::map<std::string, std::vector<Eigen::Vector3d>> blender;
  std::istringstream in(read_text(out.string()));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string variant, format;
    fields >> variant >> format;
    if (variant == "objects") {
      std::size_t count = 0, vertices = 0;
      fields >> count >> vertices;
      EXPECT_EQ(count, 1u) << format << ": the OBJ imports as one object";
      EXPECT_EQ(vertices, num_vertices) << format << ": Blender's mesh has all the vertices";
      continue;
    }
    int frame = 0;
    std::size_t index = 0;
    Eigen::Vector3d p;
    fields >> frame >> index >> p.x() >> p.y() >> p.z();
    auto& positions = blender[variant + " " + format + " " + std::to_string(frame)];
    ASSERT_EQ(positions.size(), index) << line;
    positions.push_back(p);
  }
  for (const std::string variant : {"identity", "y_up"})
    for (const std::string format : {"PC2", "MDD"})
      for (int f : frames) {
        const std::string key = variant + " " + format + " " + std::to_string(f);
        const auto& got = blender[key];
        ASSERT_EQ(got.size(), num_vertices) << key;
        double worst = 0.0, largest = 0.0;
        for (std::size_t i = 0; i < num_vertices; ++i) {
          const Eigen::Vector3d& o = ours[f][i];
          // Blender's default OBJ import turns Y-up into Z-up: (x, y, z) -> (x, -z, y)
          const Eigen::Vector3d want = variant == "identity" ? o : Eigen::Vector3d(o.x(), -o.z(), o.y());
          worst = std::max(worst, (got[i] - want).cwiseAbs().maxCoeff());
          largest = std::max(largest, want.cwiseAbs().maxCoeff());
        }
        std::cout << "blender " << key << ": max |blender - ours| = " << worst << " cm over " << num_vertices
                  << " vertices (largest coordinate " << largest << " cm)\n";
        // float precision: the caches hold float32, Blender evaluates in float32
        EXPECT_LE(worst, 2.0 * largest * 1.2e-7) << key;
      }
}

TEST(Exports, VtkReadsEveryFrameOfTheParaViewSeries) {
  const Exported x = exported("vtu");
  ASSERT_TRUE(x.error.empty()) << x.error;
  if (!have_python_vtk()) GTEST_SKIP() << "python3-vtk9 is not installed (apt-get install python3-vtk9)";
  const fs::path out = x.dir / "vtk.txt", pvd = x.vtu / "short_clip.pvd";
  ASSERT_TRUE(fs::exists(pvd));
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tests/app/vtk_read_series.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + quoted(fs::path(script)) + " " + quoted(pvd) + " " + quoted(out) + " >" +
                         quoted(x.dir / "vtk.log") + " 2>&1").c_str()),
            0)
      << read_text((x.dir / "vtk.log").string());

  const scene::Scene scene = scene::load_scene(x.scene.string());
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const io::TrajectoryCache cache = io::read_trajectory_cache(x.cache.string());
  const auto& fibers = model.fibers->fibers();
  const int num_nodes = scene.mesh.num_nodes(), num_elements = scene.mesh.num_elements();
  const int num_frames = static_cast<int>(cache.frames.size());
  ASSERT_EQ(num_frames, myofem::testing::short_clip_frames);

  // the independent run: mean displacement over all nodes, CSV rows 0.01 s apart = the frames (100 fps)
  const fs::path csv = x.dir / "mean.csv";
  ASSERT_EQ(run_myofem("simulate " + quoted(x.scene) + " --csv " + quoted(csv) + " --nset ALL", ::testing::TempDir()).exit_code, 0);
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(csv.string(), header);
  ASSERT_EQ(static_cast<int>(rows.size()), num_frames);

  std::vector<Eigen::Vector3d> vtk_mean(num_frames, Eigen::Vector3d::Zero());
  int frames_seen = 0, lines_seen = 0, locations = 0;
  double worst_u = 0.0, worst_v = 0.0, worst_f = 0.0, worst_fiber = 0.0, worst_location = 0.0, largest_u = 0.0;
  std::istringstream in(read_text(out.string()));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string tag;
    int k = 0;
    fields >> tag >> k;
    ASSERT_GE(k, 0);
    ASSERT_LT(k, num_frames) << line;
    const auto& sample = cache.frames[k];
    if (tag == "frame") {
      double time;
      int points, cells, hexes, lines, other;
      fields >> time >> points >> cells >> hexes >> lines >> other;
      EXPECT_EQ(k, frames_seen++);
      EXPECT_EQ(time, cache.header.frame_times[k]) << line;
      EXPECT_EQ(points, num_nodes) << line;
      EXPECT_EQ(hexes, num_elements) << line;
      EXPECT_EQ(lines, static_cast<int>(fibers.size())) << line;
      EXPECT_EQ(cells, hexes + lines) << line;
      EXPECT_EQ(other, 0) << line;
    } else if (tag == "u" || tag == "v" || tag == "f") {
      int p;
      Eigen::Vector3d value;
      fields >> p >> value.x() >> value.y() >> value.z();
      const Eigen::VectorXd& ours = tag == "u" ? sample.displacement : tag == "v" ? sample.velocity : sample.force;
      double& worst = tag == "u" ? worst_u : tag == "v" ? worst_v : worst_f;
      worst = std::max(worst, (value - ours.segment<3>(3 * p)).cwiseAbs().maxCoeff());
      if (tag == "u") {
        vtk_mean[k] += value / num_nodes;
        largest_u = std::max(largest_u, value.norm());
      }
    } else if (tag == "line") {
      int cell, a, b;
      double force, activation;
      fields >> cell >> a >> b >> force >> activation;
      const int fiber = cell - num_elements;
      ASSERT_GE(fiber, 0) << line;
      ASSERT_LT(fiber, static_cast<int>(fibers.size())) << line;
      EXPECT_EQ(a, fibers[fiber].node_a) << line;
      EXPECT_EQ(b, fibers[fiber].node_b) << line;
      worst_fiber = std::max(worst_fiber, std::abs(force - sample.fiber_force[fiber]));
      EXPECT_EQ(activation, sample.activation) << line;
      ++lines_seen;
    } else if (tag == "loc") {
      int cell;
      Eigen::Vector3d r, p;
      fields >> cell >> r.x() >> r.y() >> r.z() >> p.x() >> p.y() >> p.z();
      ASSERT_LT(cell, num_elements) << line;
      // our hex20 shape functions on the element's current nodes, at xi = 2 r - 1
      fem::hex20::ShapeValues n;
      fem::hex20::shape_functions(2.0 * r - Eigen::Vector3d::Ones(), n);
      Eigen::Vector3d want = Eigen::Vector3d::Zero();
      for (int i = 0; i < fem::hex20::num_nodes; ++i) {
        const int node = scene.mesh.elements(cell, i);
        want += n[i] * (scene.mesh.nodes.row(node).transpose() + sample.displacement.segment<3>(3 * node));
      }
      worst_location = std::max(worst_location, (p - want).norm());
      ++locations;
    }
  }
  EXPECT_EQ(frames_seen, num_frames);
  EXPECT_EQ(lines_seen, num_frames * static_cast<int>(fibers.size()));
  EXPECT_EQ(locations, 2 * num_elements * 4);
  double worst_mean = 0.0;
  for (int k = 0; k < num_frames; ++k) {
    EXPECT_NEAR(rows[k][0], cache.header.frame_times[k], 1e-12);
    for (int d = 0; d < 3; ++d) worst_mean = std::max(worst_mean, std::abs(vtk_mean[k][d] - rows[k][3 + d]));
  }
  std::cout << "vtk: " << frames_seen << " frames; max |vtk - cache|: displacement " << worst_u << " cm, velocity "
            << worst_v << " cm/s, nodal force " << worst_f << " dyne, fiber force " << worst_fiber
            << " dyne; max |mean displacement - simulate --nset ALL| " << worst_mean << " cm (largest displacement "
            << largest_u << " cm); max |EvaluateLocation - our hex20| " << worst_location << " cm\n";
  EXPECT_GT(largest_u, 0.01) << "the muscle must move, or the comparison proves little";
  EXPECT_EQ(worst_u, 0.0);  // %.17g round-trips doubles exactly
  EXPECT_EQ(worst_v, 0.0);
  EXPECT_EQ(worst_f, 0.0);
  EXPECT_EQ(worst_fiber, 0.0);
  EXPECT_LE(worst_mean, 1e-9);  // the CSV prints 12 digits
  EXPECT_LE(worst_location, 1e-12);
}

TEST(Exports, NeedsAnOutputAndAMatchingCache) {
  const Exported x = exported("");
  ASSERT_TRUE(x.error.empty()) << x.error;
  const auto none = run_myofem("export " + quoted(x.scene) + " --from-cache " + quoted(x.cache), ::testing::TempDir());
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_EQ(none.err.rfind("error: ", 0), 0u) << none.err;
  const fs::path other = myofem::testing::short_scene(x.dir, "other.toml", {{"poisson_ratio = 0\\.49", "poisson_ratio = 0.45"}});
  const auto mismatch = run_myofem("export " + quoted(other) + " --from-cache " + quoted(x.cache) + " --obj " +
                                       quoted(x.dir / "other.obj"),
                                   ::testing::TempDir());
  EXPECT_EQ(mismatch.exit_code, 2) << mismatch.err;
  EXPECT_EQ(mismatch.err.rfind("error: " + x.cache.string() + ": ", 0), 0u) << mismatch.err;
  EXPECT_FALSE(fs::exists(x.dir / "other.obj"));
}

// every output is checked before any is written: an --mdd into a missing
// directory stops the export before the --obj and --pc2 exist
TEST(Exports, AnUnwritableOutputStopsTheExportBeforeAnyFile) {
  const Exported x = exported("");
  ASSERT_TRUE(x.error.empty()) << x.error;
  const fs::path bad = x.dir / "missing" / "clip.mdd";
  const auto r = run_myofem("export " + quoted(x.scene) + " --from-cache " + quoted(x.cache) + " --obj " + quoted(x.obj) +
                                " --pc2 " + quoted(x.pc2) + " --mdd " + quoted(bad),
                            ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + bad.string() + ": ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(x.obj));
  EXPECT_FALSE(fs::exists(x.pc2));
}

// Without a [[surface]], what render draws is exported: the mesh's outer
// faces, whose vertices in every frame are the nodes on them, where
// `simulate --displacements` (a separate run) puts them.
TEST(Exports, ASceneWithoutSurfacesExportsTheMeshsOuterFaces) {
  const myofem::testing::ScratchDir dir("exports_mesh_surface");
  // 2 x 2 x 2 bricks: 81 nodes, 7 inside (the centre and the 6 mid-edge
  // nodes around it), 24 outer faces of 6 triangles
  const std::string text =
      "[mesh]\ngenerator = \"box\"\nsize = [2.0, 2.0, 2.0]\ndivisions = [2, 2, 2]\n"
      "[material]\nyoungs_modulus = 1e5\npoisson_ratio = 0.3\ndensity = 1.0\n"
      "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[[fixed]]\nnset = \"ZMIN\"\n[damping]\nmass = 5.0\n"
      "[simulation]\nduration = 0.1\noutput_interval = 0.05\n[render]\nfps = 20.0\n";
  const fs::path scene = dir.path() / "box.toml", bare = dir.path() / "bare.toml";
  std::ofstream(scene) << text;
  std::ofstream(bare) << text << "mesh_surface = false\n";
  const fs::path cache = dir.path() / "box.cache", obj = dir.path() / "box.obj", pc2 = dir.path() / "box.pc2",
                 csv = dir.path() / "box.csv", nodal = dir.path() / "nodal.csv";
  ASSERT_EQ(run_myofem("simulate " + quoted(scene) + " --cache " + quoted(cache), dir.path().string()).exit_code, 0);
  const auto r = run_myofem("export " + quoted(scene) + " --from-cache " + quoted(cache) + " --obj " + quoted(obj) +
                                " --pc2 " + quoted(pc2),
                            dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string obj_text = read_text(obj.string());
  long vertices = 0, faces = 0;
  std::istringstream lines(obj_text);
  for (std::string line; std::getline(lines, line);) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(vertices, 74);
  EXPECT_EQ(faces, 144);
  EXPECT_NE(obj_text.find("mesh_surface"), std::string::npos);

  // the PC2's last frame against the nodes' positions at t = 0.1 s
  ASSERT_EQ(run_myofem("simulate " + quoted(scene) + " --csv " + quoted(csv) + " --displacements " + quoted(nodal),
                       dir.path().string())
                .exit_code,
            0);
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(nodal.string(), header);
  ASSERT_FALSE(rows.empty());
  ASSERT_NEAR(rows.back()[0], 0.1, 1e-12);
  const fs::path statics = dir.path() / "rest.csv";  // node,x,y,z: the rest positions by node
  ASSERT_EQ(run_myofem("static " + quoted(scene) + " --csv " + quoted(statics), dir.path().string()).exit_code, 0);
  std::string rest_header;
  const auto rest = myofem::testing::read_numeric_csv(statics.string(), rest_header);
  ASSERT_EQ(rest.size(), 81u);
  std::vector<Eigen::Vector3d> deformed;
  for (std::size_t n = 0; n < rest.size(); ++n)  // displacement columns in node order, 3 per node after time_s
    deformed.emplace_back(Eigen::Vector3d(rest[n][1], rest[n][2], rest[n][3]) +
                          Eigen::Vector3d(rows.back()[1 + 3 * n], rows.back()[2 + 3 * n], rows.back()[3 + 3 * n]));
  const std::string pc2_bytes = read_text(pc2.string());
  ASSERT_GE(pc2_bytes.size(), 32u);
  std::int32_t points = 0, samples = 0;
  std::memcpy(&points, pc2_bytes.data() + 16, 4);
  std::memcpy(&samples, pc2_bytes.data() + 28, 4);
  ASSERT_EQ(points, 74);
  ASSERT_EQ(samples, 3);  // t = 0, 0.05, 0.1
  ASSERT_EQ(pc2_bytes.size(), 32u + 12u * points * samples);
  for (int i = 0; i < points; ++i) {
    float p[3];
    std::memcpy(p, pc2_bytes.data() + 32 + 12 * (2 * points + i), 12);
    const Eigen::Vector3d vertex(p[0], p[1], p[2]);
    double nearest = 1e300;
    for (const auto& x : deformed) nearest = std::min(nearest, (x - vertex).norm());
    EXPECT_LT(nearest, 1e-5) << "vertex " << i << " is at no node";
  }

  const auto off = run_myofem("export " + quoted(bare) + " --from-cache " + quoted(cache) + " --obj " +
                                  quoted(dir.path() / "bare.obj"),
                              dir.path().string());
  EXPECT_EQ(off.exit_code, 2);
  EXPECT_NE(off.err.find("no [[surface]] and [render] mesh_surface is off"), std::string::npos) << off.err;
}
