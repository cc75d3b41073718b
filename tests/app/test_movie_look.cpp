// What `render` draws beyond the state, through the real command:
// - a field on the surface follows the field: `displacement` on a cantilever
//   under gravity, colours read back from the pixels (against a white render
//   of the same clip, which divides the shading out) and matched to viridis
//   (published stops, not the renderer's table), rise from the clamp to the
//   tip, which has the clip's maximum, as |u| does;
// - camera keys: at each key's time the frame is byte-identical to one drawn
//   by a static [camera] set to that key;
// - the overlay's plot cursor stands at the frame time's column of the plot;
// - the contact sheet: its size and cells as laid out, each tile the frame
//   shrunk by area averaging, a label under it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "render/contact_sheet.hpp"
#include "render/frame.hpp"
#include "render/overlay_layout.hpp"
#include "render/transforms.hpp"
#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::render::RgbImage;
using myofem::testing::quoted;
using myofem::testing::read_png_image;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

std::string frame_file(const fs::path& dir, long frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04ld.png", frame);
  return (dir / name).string();
}

/// A 6 x 1 x 1 cm cantilever along x, clamped at x = 0, sagging under
/// gravity (-z) with strong mass damping (|u| grows monotonically to its
/// static sag), seen from above and in front; the mesh's outer faces drawn.
const std::string cantilever =
    "[mesh]\ngenerator = \"box\"\nsize = [6.0, 1.0, 1.0]\ndivisions = [6, 1, 1]\n"
    "[material]\nyoungs_modulus = 1e6\npoisson_ratio = 0.3\ndensity = 1.0\n"
    "[gravity]\nacceleration = [0.0, 0.0, -980.0]\n[[fixed]]\nnset = \"XMIN\"\n"
    "[damping]\nmass = 150.0\nstiffness = 1e-3\n"
    "[simulation]\nduration = 1.0\noutput_interval = 0.1\n"
    "[camera]\neye = [3.0, -7.0, 9.0]\ntarget = [3.0, 0.5, -0.5]\nfov_deg = 40.0\n"
    "[[light]]\ndirection = [-1.0, 0.2, -0.6]\nshadow = false\n"
    "[render]\nfps = 10.0\narrows = false\nground = false\nground_height = -10.0\n";

/// viridis at t, linear between entries 0, 32, ..., 224, 255 of its published
/// 256-entry table (matplotlib's _viridis_data), not the renderer's copy.
Eigen::Vector3d viridis(double t) {
  static const double index[9] = {0, 32, 64, 96, 128, 160, 192, 224, 255};
  static const double stops[9][3] = {{0.267004, 0.004874, 0.329415}, {0.278826, 0.175490, 0.483397},
                                     {0.229739, 0.322361, 0.545706}, {0.172719, 0.448791, 0.557885},
                                     {0.127568, 0.566949, 0.550556}, {0.157851, 0.683765, 0.501686},
                                     {0.369214, 0.788888, 0.382914}, {0.678489, 0.863742, 0.189503},
                                     {0.993248, 0.906157, 0.143936}};
  const double at = std::clamp(t, 0.0, 1.0) * 255.0;
  int i = 0;
  while (i < 7 && at > index[i + 1]) ++i;
  const double w = (at - index[i]) / (index[i + 1] - index[i]);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c[k] = (1 - w) * stops[i][k] + w * stops[i + 1][k];
  return c;
}

/// The t whose viridis colour is nearest `color` (display RGB).
double viridis_t(const Eigen::Vector3d& color) {
  double best = 0.0, nearest = 1e9;
  for (int k = 0; k <= 1000; ++k) {
    const double d = (viridis(k / 1000.0) - color).norm();
    if (d < nearest) nearest = d, best = k / 1000.0;
  }
  return best;
}

}  // namespace

TEST(FieldColours, DisplacementOnACantileverRisesToTheTipAsTheFieldDoes) {
  const ScratchDir dir("field_colours");
  const fs::path field_scene = dir.path() / "field.toml", white_scene = dir.path() / "white.toml";
  std::ofstream(field_scene) << cantilever << "color_by = \"displacement\"\ncolor_bar = false\n";
  std::ofstream(white_scene) << cantilever << "mesh_color = [1.0, 1.0, 1.0]\n";
  for (const fs::path& scene : {field_scene, white_scene}) {
    const auto r = run_myofem("render " + quoted(scene) + " --size 640x360 -o " + quoted(dir.path() / scene.stem()),
                              dir.path().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto s = run_myofem("simulate " + quoted(field_scene) + " --csv " + quoted(dir.path() / "rows.csv") +
                                " --displacements " + quoted(dir.path() / "u.csv"),
                            dir.path().string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv((dir.path() / "u.csv").string(), header);
  ASSERT_EQ(rows.size(), 11u);
  const std::vector<double>& last = rows.back();  // t = 1 s: the last frame, the clip's largest |u|

  // the nodes on the top face's centre line (y = 0.5, z = 1): node ids of the box generator, found by position
  const int num_nodes = static_cast<int>((last.size() - 1) / 3);
  myofem::render::Camera camera;
  camera.eye = {3.0, -7.0, 9.0};
  camera.target = {3.0, 0.5, -0.5};
  camera.fov_y_deg = 40.0;
  const RgbImage field = read_png_image(frame_file(dir.path() / "field", 10));
  const RgbImage white = read_png_image(frame_file(dir.path() / "white", 10));
  ASSERT_TRUE(field.is_valid() && white.is_valid());
  // positions from the rest box: the generator numbers nodes so that info can list them; read them from static's CSV
  const auto st = run_myofem("static " + quoted(field_scene) + " --csv " + quoted(dir.path() / "static.csv"), dir.path().string());
  ASSERT_EQ(st.exit_code, 0) << st.err;
  const auto nodes = myofem::testing::read_numeric_csv((dir.path() / "static.csv").string(), header);
  ASSERT_EQ(static_cast<int>(nodes.size()), num_nodes);
  double tip = 0.0;
  for (int n = 0; n < num_nodes; ++n) tip = std::max(tip, Eigen::Vector3d(last[1 + 3 * n], last[2 + 3 * n], last[3 + 3 * n]).norm());
  int checked = 0;
  double previous_t = -1.0;
  for (double x = 1.0; x <= 6.0; x += 1.0) {
    for (int n = 0; n < num_nodes; ++n) {
      const std::vector<double>& node = nodes[n];  // node, x, y, z, ux, uy, uz
      if (std::abs(node[1] - x) > 1e-9 || std::abs(node[2] - 0.5) > 1e-9 || std::abs(node[3] - 1.0) > 1e-9) continue;
      const Eigen::Vector3d u(last[1 + 3 * n], last[2 + 3 * n], last[3 + 3 * n]);
      const Eigen::Vector3d at = Eigen::Vector3d(node[1], node[2], node[3]) + u;
      const Eigen::Vector2d pixel = myofem::render::project_to_pixel(camera, 640, 360, at);
      const int px = static_cast<int>(pixel.x()), py = static_cast<int>(pixel.y()) + 1;  // just inside the face
      const std::uint8_t* f = field.at(px, py);
      const std::uint8_t* w = white.at(px, py);
      Eigen::Vector3d albedo;
      for (int c = 0; c < 3; ++c) albedo[c] = std::clamp(static_cast<double>(f[c]) / std::max<int>(w[c], 1), 0.0, 1.0);
      const double t = viridis_t(albedo), expected = u.norm() / tip;
      std::printf("x = %.0f cm: |u| / max = %.3f, colour read as viridis t = %.3f\n", x, expected, t);
      EXPECT_NEAR(t, expected, 0.04) << "x = " << x;
      EXPECT_GT(t, previous_t) << "x = " << x;
      previous_t = t;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
  EXPECT_GT(previous_t, 0.9) << "the tip has the clip's largest displacement: the map's top";
}

TEST(CameraKeys, AtTheirTimesTheFramesAreThoseOfAStaticCamera) {
  const ScratchDir dir("camera_keys");
  struct Key {
    double time;
    const char* eye;
    const char* target;
    const char* up;
    double fov;
  };
  // (a key's up turns the camera about its view, the world's up stays; a
  // [camera] up is the world's too: the keys here keep it vertical)
  const Key keys[] = {{0.0, "[3.0, -8.0, 4.0]", "[3.0, 0.5, -0.5]", "[0.0, 0.0, 1.0]", 40.0},
                      {0.3, "[10.0, -4.0, 5.0]", "[3.5, 0.5, -1.0]", "[0.0, 0.0, 2.0]", 30.0},
                      {0.6, "[-2.0, -6.0, 2.0]", "[2.5, 0.0, -1.0]", "[0.0, 0.0, 1.0]", 50.0}};
  std::string text = cantilever;
  text = text.substr(0, text.find("[camera]")) + text.substr(text.find("[[light]]"));
  std::string keyed = text;
  for (const Key& k : keys) {
    char entry[256];
    std::snprintf(entry, sizeof entry, "[[camera_key]]\ntime = %.1f\neye = %s\ntarget = %s\nup = %s\nfov_deg = %.1f\n",
                  k.time, k.eye, k.target, k.up, k.fov);
    keyed += entry;
  }
  const fs::path keyed_scene = dir.path() / "keyed.toml";
  std::ofstream(keyed_scene) << keyed;
  const auto r = run_myofem("render " + quoted(keyed_scene) + " --size 320x180 -o " + quoted(dir.path() / "keyed"),
                            dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const Key& k : keys) {
    char camera[256];
    std::snprintf(camera, sizeof camera, "[camera]\neye = %s\ntarget = %s\nup = %s\nfov_deg = %.1f\n", k.eye, k.target, k.up,
                  k.fov);
    const fs::path still = dir.path() / ("still_" + std::to_string(static_cast<int>(10 * k.time)) + ".toml");
    std::ofstream(still) << text << camera;
    const long frame = std::lround(10 * k.time);
    const fs::path out = dir.path() / still.stem();
    const auto s = run_myofem("render " + quoted(still) + " --size 320x180 --frames " + std::to_string(frame) + ":" +
                                  std::to_string(frame + 1) + " -o " + quoted(out),
                              dir.path().string());
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_TRUE(myofem::testing::read_text(frame_file(out, frame)) ==
                myofem::testing::read_text(frame_file(dir.path() / "keyed", frame)))
        << "key at t = " << k.time << ": frame " << frame << " differs from a static camera's";
  }
  // between the keys the camera moves: the frames differ from the keys'
  EXPECT_FALSE(myofem::testing::read_text(frame_file(dir.path() / "keyed", 1)) ==
               myofem::testing::read_text(frame_file(dir.path() / "keyed", 0)));

  // the keys work from a cache made without them: the same frames, no simulation
  const fs::path plain = dir.path() / "plain.toml", cache = dir.path() / "clip.cache";
  std::ofstream(plain) << text << "[camera]\neye = [3.0, -8.0, 4.0]\ntarget = [3.0, 0.5, -0.5]\n";
  ASSERT_EQ(run_myofem("simulate " + quoted(plain) + " --cache " + quoted(cache), dir.path().string()).exit_code, 0);
  const auto cached = run_myofem("render " + quoted(keyed_scene) + " --size 320x180 --from-cache " + quoted(cache) + " -o " +
                                     quoted(dir.path() / "cached") + " --profile",
                                 dir.path().string());
  ASSERT_EQ(cached.exit_code, 0) << cached.err;
  EXPECT_EQ(cached.err.find("profile: solve.integrate"), std::string::npos) << "simulated";
  for (long frame = 0; frame <= 10; ++frame)
    EXPECT_TRUE(myofem::testing::read_text(frame_file(dir.path() / "cached", frame)) ==
                myofem::testing::read_text(frame_file(dir.path() / "keyed", frame)))
        << "frame " << frame;
}

TEST(RenderArguments, AnUnknownFieldOrNoOutputExitsTwo) {
  const ScratchDir dir("render_arguments");
  const fs::path scene = myofem::testing::short_scene(dir, "clip.toml");
  const auto field = run_myofem("render " + quoted(scene) + " -o " + quoted(dir.path() / "f") + " --color-by strain",
                                dir.path().string());
  EXPECT_EQ(field.exit_code, 2);
  EXPECT_EQ(field.err.rfind("error: --color-by: unknown field 'strain'", 0), 0u) << field.err;
  const auto nothing = run_myofem("render " + quoted(scene), dir.path().string());
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("-o DIR"), std::string::npos) << nothing.err;
  const auto every = run_myofem("render " + quoted(scene) + " --contact-sheet " + quoted(dir.path() / "s.png") + " --every 0",
                                dir.path().string());
  EXPECT_EQ(every.exit_code, 2);
  EXPECT_NE(every.err.find("--every"), std::string::npos) << every.err;
}

TEST(Overlay, ThePlotsCursorStandsAtTheFramesTimeColumn) {
  const ScratchDir dir("overlay_cursor");
  const fs::path scene = myofem::testing::short_scene(dir, "clip.toml");
  constexpr int width = 640, height = 360;
  const auto r = run_myofem("render " + quoted(scene) + " --size 640x360 --frames 0:91 -o " + quoted(dir.path() / "frames"),
                            dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const myofem::render::OverlayLayout layout = myofem::render::overlay_layout(width, height);
  const myofem::render::PixelBox& area = layout.plot_area;
  for (long frame : {0L, 17L, 45L, 90L}) {
    const RgbImage image = read_png_image(frame_file(dir.path() / "frames", frame));
    ASSERT_TRUE(image.is_valid());
    // the leftmost column of the area most of whose rows have the cursor's colour
    int found = -1;
    for (int x = area.x; x < area.right() && found < 0; ++x) {
      int hits = 0;
      for (int y = area.y; y < area.bottom(); ++y) {
        const std::uint8_t* rgb = image.at(x, y);
        hits += std::abs(rgb[0] - 217) < 12 && std::abs(rgb[1] - 31) < 12 && std::abs(rgb[2] - 26) < 12;
      }
      if (hits > area.height / 2) found = x;
    }
    // the clip: 0 .. 0.9 s at 100 fps; time t at area.x + round(t / 0.9 (width - 1))
    const double t = frame / 100.0;
    const int expected = area.x + static_cast<int>(std::lround(t / 0.9 * (area.width - 1)));
    EXPECT_EQ(found, expected) << "frame " << frame;
  }
}

TEST(ContactSheet, EveryNthFrameShrunkInRowsWithItsLabel) {
  const ScratchDir dir("contact_sheet");
  const fs::path scene = myofem::testing::short_scene(dir, "clip.toml");
  const fs::path sheet_path = dir.path() / "sheet.png";
  const auto r = run_myofem("render " + quoted(scene) + " --size 640x360 --frames 0:10 -o " + quoted(dir.path() / "frames") +
                                " --contact-sheet " + quoted(sheet_path) + " --every 3",
                            dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RgbImage sheet = read_png_image(sheet_path.string());
  ASSERT_TRUE(sheet.is_valid());
  // frames 0, 3, 6, 9: four tiles, two by two, each 320 x 180 (half the frame)
  const myofem::render::ContactSheetLayout layout = myofem::render::contact_sheet_layout(4, 640, 360);
  EXPECT_EQ(layout.columns, 2);
  EXPECT_EQ(layout.rows, 2);
  EXPECT_EQ(layout.tile_width, 320);
  EXPECT_EQ(layout.tile_height, 180);
  EXPECT_EQ(sheet.width, layout.width);
  EXPECT_EQ(sheet.height, layout.height);
  for (int tile = 0; tile < 4; ++tile) {
    const RgbImage frame = read_png_image(frame_file(dir.path() / "frames", 3 * tile));
    ASSERT_TRUE(frame.is_valid());
    const myofem::render::PixelBox cell = layout.tile(tile);
    int worst = 0;
    for (int y = 0; y < cell.height; ++y)
      for (int x = 0; x < cell.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const int mean = (frame.at(2 * x, 2 * y)[c] + frame.at(2 * x + 1, 2 * y)[c] + frame.at(2 * x, 2 * y + 1)[c] +
                            frame.at(2 * x + 1, 2 * y + 1)[c] + 2) / 4;
          worst = std::max(worst, std::abs(sheet.at(cell.x + x, cell.y + y)[c] - mean));
        }
    EXPECT_LE(worst, 1) << "tile " << tile << ": not frame " << 3 * tile << " shrunk";
    // the label band has light text on the dark background
    const myofem::render::PixelBox band = layout.label(tile);
    int text = 0;
    for (int y = band.y; y < band.bottom(); ++y)
      for (int x = band.x; x < band.right(); ++x) text += sheet.at(x, y)[0] > 150;
    EXPECT_GT(text, 20) << "no label under tile " << tile;
  }
  // a sheet alone: no frames written
  const auto only = run_myofem("render " + quoted(scene) + " --size 160x90 --contact-sheet " + quoted(dir.path() / "only.png") +
                                   " --every 30",
                               dir.path().string());
  ASSERT_EQ(only.exit_code, 0) << only.err;
  const RgbImage small = read_png_image((dir.path() / "only.png").string());
  EXPECT_EQ(small.width, myofem::render::contact_sheet_layout(4, 160, 90).width);  // frames 0, 30, 60, 90
}
