// `myofem cage` as a user runs it: surfaces in every format assimp reads, in
// any unit and pose, the refusals, the options, the deck checked by CalculiX,
// the scene that runs, [mesh] generator = "cage", and the real BodyParts3D
// muscles (when ../shared/anatomy is there).

#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "embed/point_location.hpp"
#include "embed/surface_embedding.hpp"
#include "fem/inp_reader.hpp"
#include "tests/app/run_command.hpp"
#include "tests/cage/mesh_shapes.hpp"
#include "tests/cage/test_surfaces.hpp"

namespace myofem {
namespace {

namespace fs = std::filesystem;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) {
    dir = fs::temp_directory_path() / ("myofem_cage_cmd_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    if (!std::getenv("MYOFEM_KEEP_CAGE_TMP")) fs::remove_all(dir);
  }
  std::string path(const std::string& file) const { return (dir / file).string(); }
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// A number from the one-line JSON report.
double json_number(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, pattern)) {
    ADD_FAILURE() << key << " not in " << json;
    return NAN;
  }
  return std::stod(m[1]);
}

/// Writes `mesh` in an assimp export format ("obj", "stl", "stlb", "ply", "plyb", "gltf2", "glb2", "fbx", ...).
void export_mesh(const embed::TriangleMesh& mesh, const std::string& format, const std::string& path) {
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned int[1]{0};
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh*[1]{new aiMesh()};
  aiMesh* m = scene.mMeshes[0];
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.num_vertices());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (int v = 0; v < mesh.num_vertices(); ++v)
    m->mVertices[v] = aiVector3D(static_cast<float>(mesh.vertices(v, 0)), static_cast<float>(mesh.vertices(v, 1)),
                                 static_cast<float>(mesh.vertices(v, 2)));
  m->mNumFaces = static_cast<unsigned>(mesh.num_triangles());
  m->mFaces = new aiFace[m->mNumFaces];
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    m->mFaces[t].mNumIndices = 3;
    m->mFaces[t].mIndices = new unsigned int[3]{static_cast<unsigned>(mesh.triangles(t, 0)),
                                                static_cast<unsigned>(mesh.triangles(t, 1)),
                                                static_cast<unsigned>(mesh.triangles(t, 2))};
  }
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(&scene, format, path), aiReturn_SUCCESS) << format << ": " << exporter.GetErrorString();
}

struct Caged {
  testing::CommandResult result;
  fem::Mesh mesh;
};

Caged cage(const std::string& args, const Scratch& scratch, const std::string& dir = "out") {
  Caged c;
  c.result = run_myofem("cage " + args + " -o " + quote(scratch.path(dir)), scratch.dir.string());
  if (c.result.exit_code == 0) c.mesh = fem::read_inp(scratch.path(dir + "/cage.inp"));
  return c;
}

/// The largest distance from a node of b, moved by `back`, to the nearest node of a.
double node_set_distance(const fem::Mesh& a, const fem::Mesh& b, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& back) {
  double worst = 0.0;
  for (int n = 0; n < b.num_nodes(); ++n) {
    const Eigen::Vector3d p = back(b.nodes.row(n).transpose());
    double nearest = INFINITY;
    for (int m = 0; m < a.num_nodes(); ++m) nearest = std::min(nearest, (a.nodes.row(m).transpose() - p).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(CageCommand, WritesTheDeckTheSceneAndOneJsonLine) {
  const Scratch scratch("basic");
  testing::write_obj(testing::banana(6.0, 1.0, 0.9), scratch.path("banana.obj"));
  const Caged c = cage(quote(scratch.path("banana.obj")), scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(std::count(c.result.out.begin(), c.result.out.end(), '\n'), 1);
  EXPECT_EQ(json_number(c.result.out, "nodes"), c.mesh.num_nodes());
  EXPECT_EQ(json_number(c.result.out, "vertices_outside"), 0);
  EXPECT_LE(json_number(c.result.out, "volume_ratio"), 2.0);
  EXPECT_GT(json_number(c.result.out, "worst_scaled_jacobian"), 0.25);
  EXPECT_GT(json_number(c.result.out, "build_seconds"), 0.0);
  EXPECT_TRUE(c.result.err.empty()) << c.result.err;
  ASSERT_NE(c.mesh.find_node_set("ORIGIN"), nullptr);
  ASSERT_NE(c.mesh.find_node_set("INSERTION"), nullptr);
  ASSERT_NE(c.mesh.find_element_set("MUSCLE"), nullptr);
  // the scene runs as written
  const testing::CommandResult info = run_myofem("info " + quote(scratch.path("out/scene.toml")), scratch.dir.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"tendons\": "), std::string::npos);
  EXPECT_NE(read_text(scratch.path("out/scene.toml")).find("file = \"../banana.obj\""), std::string::npos);
  // its movie has the overlay (the time, the activation, the force against time), as the shipped clips do
  EXPECT_NE(read_text(scratch.path("out/scene.toml")).find("\noverlay = true"), std::string::npos);
}

TEST(CageCommand, EveryFormatAssimpReadsGivesTheSameCage) {
  const Scratch scratch("formats");
  const embed::TriangleMesh muscle = testing::banana(5.0, 1.1, 0.8, 40, 32);
  testing::write_obj(muscle, scratch.path("muscle.obj"));
  const Caged reference = cage(quote(scratch.path("muscle.obj")), scratch, "obj");
  ASSERT_EQ(reference.result.exit_code, 0) << reference.result.err;
  for (const auto& [format, file] : std::map<std::string, std::string>{
           {"stl", "muscle_ascii.stl"}, {"stlb", "muscle_binary.stl"}, {"ply", "muscle.ply"}, {"plyb", "muscle_binary.ply"},
           {"gltf2", "muscle.gltf"}, {"glb2", "muscle.glb"}, {"fbxa", "muscle.fbx"}}) {
    export_mesh(muscle, format, scratch.path(file));
    const Caged c = cage(quote(scratch.path(file)), scratch, format);
    ASSERT_EQ(c.result.exit_code, 0) << format << ": " << c.result.err;
    ASSERT_EQ(c.mesh.num_nodes(), reference.mesh.num_nodes()) << format;
    // the files hold floats: the same cage to 0.1% of its length (a vertex
    // rounded to a float can move a sample of the winding-number grid across
    // the surface)
    EXPECT_LT(node_set_distance(reference.mesh, c.mesh, [](const Eigen::Vector3d& x) { return x; }),
              1e-3 * json_number(reference.result.out, "length_cm"))
        << format;
  }
}

TEST(CageCommand, FlippedTrianglesAndDuplicatedVerticesDoNotChangeTheCage) {
  const Scratch scratch("messy");
  const embed::TriangleMesh muscle = testing::twisted_ellipse(0.8, 8.0, 40, 32);
  testing::write_obj(muscle, scratch.path("clean.obj"));
  // a soup: every triangle its own three vertices (as an STL stores them), every third turned over
  embed::TriangleMesh messy;
  messy.vertices.resize(3 * muscle.num_triangles(), 3);
  messy.triangles.resize(muscle.num_triangles(), 3);
  for (int t = 0; t < muscle.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) messy.vertices.row(3 * t + k) = muscle.vertices.row(muscle.triangles(t, k));
    messy.triangles.row(t) << 3 * t, 3 * t + (t % 3 == 0 ? 2 : 1), 3 * t + (t % 3 == 0 ? 1 : 2);
  }
  testing::write_obj(messy, scratch.path("messy.obj"));
  const Caged a = cage(quote(scratch.path("clean.obj")), scratch, "clean");
  const Caged b = cage(quote(scratch.path("messy.obj")), scratch, "messy");
  ASSERT_EQ(a.result.exit_code, 0) << a.result.err;
  ASSERT_EQ(b.result.exit_code, 0) << b.result.err;
  ASSERT_EQ(a.mesh.num_nodes(), b.mesh.num_nodes());
  // the same cage, to the winding-number tree's sampling noise (it is built in another order)
  EXPECT_LT(node_set_distance(a.mesh, b.mesh, [](const Eigen::Vector3d& x) { return x; }),
            1e-3 * json_number(a.result.out, "length_cm"));
  EXPECT_EQ(json_number(b.result.out, "holes"), 0);
  EXPECT_NEAR(json_number(b.result.out, "surface_volume_cm3"), json_number(a.result.out, "surface_volume_cm3"), 1e-9);
}

TEST(CageCommand, ABinaryFbxFromBlenderIsCaged) {
  // assimp 5.2's own binary FBX writer makes files its reader refuses, so the
  // binary FBX comes from Blender (which turns it to its axes and units)
  if (std::system("command -v blender >/dev/null 2>&1") != 0) GTEST_SKIP() << "blender is not installed (apt-get install blender)";
  const Scratch scratch("fbx");
  testing::write_obj(testing::banana(5.0, 1.1, 0.8, 40, 32), scratch.path("muscle.obj"));
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tests/app/blender_obj_to_fbx.py";
  const std::string command = "blender -b --factory-startup --python " + quote(script) + " -- " + quote(scratch.path("muscle.obj")) +
                              " " + quote(scratch.path("muscle.fbx")) + " >" + quote(scratch.path("blender.log")) + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(scratch.path("blender.log"));
  ASSERT_EQ(read_text(scratch.path("muscle.fbx")).substr(0, 18), "Kaydara FBX Binary");
  const Caged reference = cage(quote(scratch.path("muscle.obj")), scratch, "obj");
  const Caged c = cage(quote(scratch.path("muscle.fbx")), scratch, "fbx");
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.mesh.num_nodes(), reference.mesh.num_nodes());
  EXPECT_EQ(json_number(c.result.out, "vertices_outside"), 0);
  EXPECT_NEAR(json_number(c.result.out, "volume_ratio"), json_number(reference.result.out, "volume_ratio"), 1e-3);
}

TEST(CageCommand, MillimetresAndAnyPoseGiveTheSameCageMoved) {
  const Scratch scratch("pose");
  const embed::TriangleMesh muscle = testing::twisted_ellipse(1.0, 8.0, 40, 32);
  testing::write_obj(muscle, scratch.path("cm.obj"));
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.9, Eigen::Vector3d(1.0, 0.4, -0.7).normalized()).toRotationMatrix();
  const Eigen::Vector3d offset(-230.0, 85.0, 1100.0);  // mm, as BodyParts3D's whole-body frame
  testing::write_obj(testing::transformed(muscle, r, offset, 10.0), scratch.path("mm.obj"));
  const Caged a = cage(quote(scratch.path("cm.obj")), scratch, "cm");
  const Caged b = cage(quote(scratch.path("mm.obj")) + " --unit mm", scratch, "mm");
  ASSERT_EQ(a.result.exit_code, 0) << a.result.err;
  ASSERT_EQ(b.result.exit_code, 0) << b.result.err;
  ASSERT_EQ(a.mesh.num_nodes(), b.mesh.num_nodes());
  EXPECT_NEAR(json_number(a.result.out, "cage_volume_cm3"), json_number(b.result.out, "cage_volume_cm3"),
              1e-4 * json_number(a.result.out, "cage_volume_cm3"));
  EXPECT_LT(node_set_distance(a.mesh, b.mesh, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(r.transpose() * (x - 0.1 * offset)); }),
            1e-3);
  // the scene draws the surface in its unit
  EXPECT_NE(read_text(scratch.path("mm/scene.toml")).find("scale = 0.1 "), std::string::npos);
}

TEST(CageCommand, RefusalsSayWhyInOneLineAndWriteNothing) {
  const Scratch scratch("refusals");
  testing::write_obj(testing::sheet(), scratch.path("sheet.obj"));
  embed::TriangleMesh tube = testing::tube_surface([](double t) { return Eigen::Vector3d(0.0, 0.0, 8.0 * t); },
                                                   [](double) { return testing::TubeSection{1.0, 1.0}; }, 16, 24,
                                                   Eigen::Vector3d::UnitX());
  tube.triangles.conservativeResize(tube.num_triangles() - 2 * 24, 3);
  testing::write_obj(tube, scratch.path("open_tube.obj"));
  std::ofstream(scratch.path("points.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  std::ofstream(scratch.path("nan.obj")) << "v 0 0 0\nv 1 0 0\nv 0 nan 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  std::ofstream(scratch.path("garbage.stl"), std::ios::binary) << std::string("\x01\x02 not a surface \xff\xfe", 20);
  testing::write_obj(testing::spindle(), scratch.path("good.obj"));
  struct Case {
    std::string args, says;
  };
  for (const Case& c : std::vector<Case>{
           {quote(scratch.path("sheet.obj")), "open"},
           {quote(scratch.path("open_tube.obj")), "open"},
           {quote(scratch.path("points.obj")), "no triangles"},
           {quote(scratch.path("nan.obj")), "finite"},
           {quote(scratch.path("garbage.stl")), ""},
           {quote(scratch.path("missing.obj")), "cannot read"},
           {quote(scratch.dir.string()), "directory"},
           {quote(scratch.path("good.obj")) + " --bricks 2x2", "AxBxC"},
           {quote(scratch.path("good.obj")) + " --bricks 0x1x4", "bricks"},
           {quote(scratch.path("good.obj")) + " --fiber-direction 0,0,0", "zero"},
           {quote(scratch.path("good.obj")) + " --attach " + quote(scratch.path("missing_bone.obj")), "cannot read"},
           {quote(scratch.path("good.obj")) + " --attach " + quote(scratch.path("sheet.obj")) + ":0.001", "no cage node"},
       }) {
    const testing::CommandResult r = run_myofem("cage " + c.args + " -o " + quote(scratch.path("never")), scratch.dir.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(scratch.path("never"))) << c.args;
  }
  // an existing DIR is left as it was
  fs::create_directories(scratch.path("kept"));
  std::ofstream(scratch.path("kept/cage.inp")) << "old";
  EXPECT_EQ(run_myofem("cage " + quote(scratch.path("sheet.obj")) + " -o " + quote(scratch.path("kept")), scratch.dir.string()).exit_code, 2);
  EXPECT_EQ(read_text(scratch.path("kept/cage.inp")), "old");
  EXPECT_FALSE(fs::exists(scratch.path("kept/scene.toml")));
  // --unit takes mm, cm and m only (CLI11 says so)
  EXPECT_EQ(run_myofem("cage " + quote(scratch.path("good.obj")) + " --unit in -o " + quote(scratch.path("never")), scratch.dir.string()).exit_code, 2);
}

TEST(CageCommand, ASmallHoleIsAWarningAndACage) {
  const Scratch scratch("hole");
  testing::write_obj(testing::without_triangle(testing::spindle(), 777), scratch.path("holed.obj"));
  const Caged c = cage(quote(scratch.path("holed.obj")), scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_NE(c.result.err.find("warning: "), std::string::npos);
  EXPECT_NE(c.result.err.find("small hole"), std::string::npos);
  EXPECT_EQ(json_number(c.result.out, "holes"), 1);
  EXPECT_EQ(json_number(c.result.out, "vertices_outside"), 0);
}

TEST(CageCommand, BricksFiberDirectionAndBonesReachTheDeckAndTheScene) {
  const Scratch scratch("options");
  testing::write_obj(testing::spindle(8.0, 1.0), scratch.path("muscle.obj"));
  testing::write_obj(testing::icosphere(2, 1.0, Eigen::Vector3d(0.0, 0.0, 9.4)), scratch.path("femur.obj"));
  const Caged c = cage(quote(scratch.path("muscle.obj")) + " --bricks 3x2x5 --fiber-direction 0,0.5,1 --attach " +
                           quote(scratch.path("femur.obj") + ":0.5"),
                       scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(c.mesh.num_elements(), 30);
  const std::vector<int>* femur = c.mesh.find_node_set("FEMUR");
  ASSERT_NE(femur, nullptr);
  EXPECT_GT(femur->size(), 0u);
  for (int n : *femur) EXPECT_GT(c.mesh.nodes(n, 2), 7.0);  // near the ball at the top
  const std::string scene = read_text(scratch.path("out/scene.toml"));
  EXPECT_NE(scene.find("nset = \"FEMUR\""), std::string::npos);
  EXPECT_NE(scene.find("fiber_direction = [0.0, 0.447214, 0.894427]"), std::string::npos) << scene;
  EXPECT_NE(scene.find("pennation_deg = "), std::string::npos);
  EXPECT_NE(scene.find("file = \"../femur.obj\""), std::string::npos);
  EXPECT_NEAR(json_number(c.result.out, "fiber_angle_deg"), std::atan(0.5) * 180.0 / M_PI, 3.0);
  const testing::CommandResult info = run_myofem("info " + quote(scratch.path("out/scene.toml")), scratch.dir.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  // one bone per --attach: a surface named after it is still the surface
  const Caged before = cage("--attach " + quote(scratch.path("femur.obj") + ":0.5") + " " + quote(scratch.path("muscle.obj")), scratch,
                            "before");
  ASSERT_EQ(before.result.exit_code, 0) << before.result.err;
  EXPECT_NE(before.mesh.find_node_set("FEMUR"), nullptr);
}

}  // namespace
}  // namespace myofem

namespace myofem {
namespace {

/// Displacements by node id from a ccx .dat NODE PRINT block.
std::map<long, Eigen::Vector3d> read_ccx_displacements(const std::string& path) {
  std::map<long, Eigen::Vector3d> u;
  std::istringstream in(read_text(path));
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("displacements") != std::string::npos) {
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream fields(line);
    long id;
    Eigen::Vector3d d;
    if (fields >> id >> d[0] >> d[1] >> d[2]) u[id] = d;
  }
  return u;
}

TEST(CageCommand, CalculixAcceptsTheDeckAndAgreesWithStaticOnAGravitySagHeldAtOrigin) {
  ASSERT_EQ(std::system("command -v ccx >/dev/null 2>&1"), 0) << "ccx is not installed (apt-get install calculix-ccx)";
  const Scratch scratch("ccx");
  // a bent, tapered muscle: curved bricks, mid-edge nodes off the chords
  testing::write_obj(testing::banana(6.0, 1.2, 1.0, 40, 32), scratch.path("banana.obj"));
  const Caged c = cage(quote(scratch.path("banana.obj")), scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  const double youngs = 5e4, poisson = 0.45, density = 1.04;
  std::ofstream(scratch.path("out/sag.inp")) << "*INCLUDE, INPUT=cage.inp\n*MATERIAL, NAME=MUSCLE\n*ELASTIC\n" << youngs << ", "
                                             << poisson << "\n*DENSITY\n" << density
                                             << "\n*SOLID SECTION, ELSET=MUSCLE, MATERIAL=MUSCLE\n*STEP\n*STATIC\n"
                                                "*BOUNDARY\nORIGIN, 1, 3\n*DLOAD\nMUSCLE, GRAV, 980.0, 0.0, 0.0, -1.0\n"
                                                "*NODE PRINT, NSET=ALL\nU\n*END STEP\n";
  const std::string run = "cd " + quote(scratch.path("out")) + " && OMP_NUM_THREADS=1 ccx -i sag > ccx.log 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << read_text(scratch.path("out/ccx.log"));
  const std::map<long, Eigen::Vector3d> ccx = read_ccx_displacements(scratch.path("out/sag.dat"));
  ASSERT_EQ(static_cast<int>(ccx.size()), c.mesh.num_nodes()) << read_text(scratch.path("out/ccx.log"));

  std::ofstream(scratch.path("out/sag.toml")) << "[mesh]\nfile = \"cage.inp\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = "
                                              << youngs << "\npoisson_ratio = " << poisson << "\ndensity = " << density
                                              << "\n[gravity]\nacceleration = [0.0, 0.0, -980.0]\n[[fixed]]\nnset = \"ORIGIN\"\n";
  const testing::CommandResult r =
      run_myofem("static " + quote(scratch.path("out/sag.toml")) + " --csv " + quote(scratch.path("out/sag.csv")), scratch.dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = testing::read_numeric_csv(scratch.path("out/sag.csv"), header);
  ASSERT_EQ(header, "node,x,y,z,ux,uy,uz");
  ASSERT_EQ(static_cast<int>(rows.size()), c.mesh.num_nodes());
  double largest = 0.0, difference = 0.0;
  for (const auto& row : rows) {
    const Eigen::Vector3d ours(row[4], row[5], row[6]);
    const Eigen::Vector3d theirs = ccx.at(static_cast<long>(row[0]));
    largest = std::max(largest, theirs.cwiseAbs().maxCoeff());
    difference = std::max(difference, (ours - theirs).cwiseAbs().maxCoeff());
  }
  ASSERT_GT(largest, 1e-3);  // it sags
  EXPECT_LT(difference, 1e-6 * largest + 1e-12) << "largest " << largest;  // ccx prints 7 digits
}

/// BodyParts3D (../shared/anatomy, or MYOFEM_ANATOMY_DIR): found upward from the checkout.
fs::path anatomy_dir() {
  if (const char* dir = std::getenv("MYOFEM_ANATOMY_DIR")) return dir;
  fs::path at = fs::absolute(MYOFEM_SOURCE_DIR);
  for (int up = 0; up < 4; ++up, at = at.parent_path())
    if (fs::exists(at / "shared/anatomy/bodyparts3d")) return at / "shared/anatomy/bodyparts3d";
  return {};
}

class RealMuscle : public ::testing::TestWithParam<const char*> {};

TEST_P(RealMuscle, IsCagedWithEveryVertexInsideAGoodBrick) {
  const fs::path dir = anatomy_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared/anatomy/bodyparts3d above the checkout (set MYOFEM_ANATOMY_DIR)";
  const Scratch scratch(std::string("anatomy_") + GetParam());
  const std::string file = (dir / (std::string(GetParam()) + ".stl")).string();
  const Caged c = cage(quote(file) + " --unit mm", scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  EXPECT_EQ(json_number(c.result.out, "vertices_outside"), 0);
  EXPECT_GT(json_number(c.result.out, "min_jacobian_cm3"), 0.0);
  EXPECT_GT(json_number(c.result.out, "worst_scaled_jacobian"), 0.15);
  EXPECT_LE(json_number(c.result.out, "volume_ratio"), 2.3);  // "at most about twice"
  // the embedding's own search: every vertex inside a brick (or on a face,
  // found a rounding error from it)
  const embed::TriangleMesh surface = embed::load_surface(file, 0.1);
  const embed::PointLocator locator(c.mesh);
  int outside = 0;
  for (int v = 0; v < surface.num_vertices(); ++v) {
    const embed::MeshLocation at = locator.locate(surface.vertices.row(v).transpose(), 0.0);
    outside += at.inside || at.distance < 1e-12 ? 0 : 1;
  }
  EXPECT_EQ(outside, 0);
}

// biceps (long head, with its handle; short head, with stray pieces),
// brachialis, the three triceps heads, lateral gastrocnemius (49,000
// triangles), soleus (69,000)
INSTANTIATE_TEST_SUITE_P(BodyParts3D, RealMuscle,
                         ::testing::Values("FMA37686", "FMA37684", "FMA37668", "FMA37695", "FMA37697", "FMA37699",
                                           "FMA45960", "FMA22558"));

TEST(RealMuscle, TheBrachialisHoldsOnToTheHumerus) {
  const fs::path dir = anatomy_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared/anatomy/bodyparts3d above the checkout (set MYOFEM_ANATOMY_DIR)";
  const Scratch scratch("anatomy_attach");
  const Caged c = cage(quote((dir / "FMA37668.stl").string()) + " --unit mm --attach " + quote((dir / "FMA23130.stl").string() + ":0.5"),
                       scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  const std::vector<int>* humerus = c.mesh.find_node_set("FMA23130");
  ASSERT_NE(humerus, nullptr);
  EXPECT_GT(humerus->size(), 3u);
  const testing::CommandResult info = run_myofem("info " + quote(scratch.path("out/scene.toml")), scratch.dir.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"tendons\": "), std::string::npos);
}

TEST(CageGenerator, ASceneCagesItsSurfaceOnceAndRebuildsWhenTheSurfaceChanges) {
  const Scratch scratch("generator");
  testing::write_obj(testing::banana(5.0, 1.0, 0.9, 30, 24), scratch.path("muscle.obj"));
  testing::write_obj(testing::icosphere(2, 0.8, Eigen::Vector3d(5.0, -0.9, 0.0)), scratch.path("bone.obj"));
  std::ofstream(scratch.path("scene.toml")) << "[mesh]\ngenerator = \"cage\"\nsurface = \"muscle.obj\"\nunit = \"cm\"\n"
                                               "bricks = [2, 1, 5]\nattach = [{ file = \"bone.obj\", distance = 0.4 }]\n"
                                               "[material]\nyoungs_modulus = 1e4\npoisson_ratio = 0.45\ndensity = 1.0\n"
                                               "[[fixed]]\nnset = \"BONE\"\n";
  const auto info = [&] { return run_myofem("info --profile " + quote(scratch.path("scene.toml")), scratch.dir.string()); };
  const testing::CommandResult first = info();
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("profile: cage.build"), std::string::npos);
  EXPECT_NE(first.out.find("\"elements\": 10"), std::string::npos) << first.out;
  ASSERT_TRUE(fs::exists(scratch.path("scene.cage.inp")));
  EXPECT_EQ(read_text(scratch.path("scene.cage.inp")).rfind("** myofem cage key ", 0), 0u);
  const testing::CommandResult second = info();
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(second.err.find("profile: cage.build"), std::string::npos) << "the cache was not used";
  EXPECT_EQ(second.out, first.out);
  testing::write_obj(testing::banana(5.2, 1.0, 0.9, 30, 24), scratch.path("muscle.obj"));
  const testing::CommandResult third = info();
  ASSERT_EQ(third.exit_code, 0) << third.err;
  EXPECT_NE(third.err.find("profile: cage.build"), std::string::npos) << "a changed surface kept the old cage";
}

TEST(CageGenerator, TheShippedOwnMuscleSceneCagesItsSurfaceAndContracts) {
  // a copy, so that its cache is written there, not beside the source's scene
  const Scratch scratch("own_muscle");
  const fs::path source(MYOFEM_SOURCE_DIR);
  fs::create_directories(scratch.dir / "scenes");
  fs::create_directories(scratch.dir / "assets");
  fs::copy_file(source / "scenes/own_muscle.toml", scratch.dir / "scenes/own_muscle.toml");
  for (const char* asset : {"own_muscle.obj", "own_bone.obj"}) fs::copy_file(source / "assets" / asset, scratch.dir / "assets" / asset);
  const std::string scene = scratch.path("scenes/own_muscle.toml");
  const testing::CommandResult r =
      run_myofem("simulate " + quote(scene) + " --csv " + quote(scratch.path("clip.csv")), scratch.dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the same cage as the command makes from the same surface and bone
  const Caged c = cage(quote(scratch.path("assets/own_muscle.obj")) + " --attach " + quote(scratch.path("assets/own_bone.obj") + ":0.5"),
                       scratch);
  ASSERT_EQ(c.result.exit_code, 0) << c.result.err;
  const fem::Mesh cached = fem::read_inp(scratch.path("scenes/own_muscle.cage.inp"));
  EXPECT_EQ(cached.nodes, c.mesh.nodes);
  EXPECT_EQ(cached.node_sets, c.mesh.node_sets);
  // relaxed it hangs on its tendons; activated it pulls with about F0 (the fibers at about rest length)
  std::string header;
  const auto rows = testing::read_numeric_csv(scratch.path("clip.csv"), header);
  ASSERT_EQ(header.rfind("time_s,force_dyn,activation", 0), 0u) << header;
  ASSERT_GT(rows.size(), 290u);
  const double f0 = json_number(c.result.out, "max_isometric_force_dyn");
  EXPECT_LT(rows[140][1], 0.2 * f0) << "relaxed at t = 1.4 s";
  EXPECT_GT(rows.back()[1], 0.5 * f0) << "active at t = 3 s";
  EXPECT_LT(rows.back()[1], 1.5 * f0);
}

TEST(CageGenerator, BadKeysAndRefusedSurfacesNameTheScenesLine) {
  const Scratch scratch("generator_errors");
  testing::write_obj(testing::sheet(), scratch.path("sheet.obj"));
  testing::write_obj(testing::spindle(), scratch.path("good.obj"));
  struct Case {
    std::string mesh, says;
  };
  for (const Case& c : std::vector<Case>{
           {"surface = \"missing.obj\"", ":3: [mesh] surface: surface file"},
           {"surface = \"sheet.obj\"", ":3: [mesh] surface: sheet.obj: the surface is open"},
           {"surface = \"good.obj\"\nunit = \"inch\"", ":4: [mesh] unit: unknown unit 'inch'"},
           {"surface = \"good.obj\"\nbricks = [2, 2]", ":4: [mesh] bricks: must be [across, across, along]"},
           {"surface = \"good.obj\"\nbricks = [2, 2, 0]", ":4: [mesh] bricks: bricks along"},
           {"surface = \"good.obj\"\nattach = [{ file = \"good.obj\", distanse = 1.0 }]", ":4: unknown key 'distanse' in [mesh] attach"},
           {"surface = \"good.obj\"\nattach = [{ file = \"nope.obj\" }]", ":4: [mesh] attach file: bone file"},
           {"surface = \"good.obj\"\ndivisions = [1, 1, 1]", ":4: unknown key 'divisions' in [mesh]"},
       }) {
    std::ofstream(scratch.path("scene.toml")) << "[mesh]\ngenerator = \"cage\"\n" << c.mesh
                                              << "\n[material]\nyoungs_modulus = 1e4\npoisson_ratio = 0.45\ndensity = 1.0\n";
    const testing::CommandResult r = run_myofem("info " + quote(scratch.path("scene.toml")), scratch.dir.string());
    EXPECT_EQ(r.exit_code, 2) << c.mesh;
    EXPECT_NE(r.err.find("scene.toml" + c.says), std::string::npos) << c.mesh << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace myofem
