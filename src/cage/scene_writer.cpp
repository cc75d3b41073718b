#include "cage/scene_writer.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "cage/cage_lattice.hpp"
#include "cage/muscle_sizing.hpp"

namespace myofem::cage {

namespace {

constexpr int comment_column = 32;
constexpr double gravity = 980.0;                  // cm/s^2
constexpr double tendon_length_fraction = 1.0 / 12.0;  // the frog's 0.5 cm of 6 cm
constexpr double tie_length_fraction = 1.0 / 24.0;

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  std::string text = out.str();
  // TOML wants a digit after the point and takes 1e5 as a float only with a point or exponent
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string vector3(const Eigen::Vector3d& v) {
  // round away the noise of a unit vector's last digits
  const auto clean = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  return "[" + number(clean(v[0])) + ", " + number(clean(v[1])) + ", " + number(clean(v[2])) + "]";
}

class Writer {
 public:
  void text(const std::string& line) { m_out << line << "\n"; }
  /// A key, its value and the comment every value gets.
  void key(const std::string& name, const std::string& value, const std::string& comment) {
    std::string line = name + " = " + value;
    if (line.size() + 1 < comment_column) line.append(comment_column - line.size(), ' ');
    else line += "  ";
    m_out << line << "# " << comment << "\n";
  }
  std::string str() const { return m_out.str(); }

 private:
  std::ostringstream m_out;
};

}  // namespace

std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      std::ostringstream code;
      code << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c);
      out += code.str();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

SceneNumbers scene_numbers(const CagedMuscle& muscle) {
  const Cage& cage = muscle.cage;
  SceneNumbers n;
  n.fiber_length = cage.surface_length;
  n.max_isometric_force = max_isometric_force(cage.surface_volume, n.fiber_length);
  n.youngs_modulus = scaled_youngs_modulus(n.fiber_length);
  n.density = frog_density * cage.surface_volume / cage.cage_volume;
  scaled_damping(n.fiber_length, n.mass_damping, n.stiffness_damping);
  // gravity across the line of action, as near world -y as that allows (-z for a muscle along y)
  const Eigen::Vector3d along = cage.origin_direction;
  Eigen::Vector3d down = -Eigen::Vector3d::UnitY();
  if (std::abs(along.dot(down)) > 0.9) down = -Eigen::Vector3d::UnitZ();
  down = (down - down.dot(along) * along).normalized();
  n.gravity = gravity * down;
  n.tendon_rest_length = tendon_length_fraction * n.fiber_length;
  return n;
}

std::string cage_scene(const CagedMuscle& muscle, const CageJob& job, const ScenePaths& paths) {
  const Cage& cage = muscle.cage;
  const SceneNumbers n = scene_numbers(muscle);
  const double ratio = cage.cage_volume / cage.surface_volume;
  Writer w;
  std::ostringstream head;
  head << std::setprecision(3);
  w.text("# " + paths.title + ", caged by `myofem cage`: " + std::to_string(cage.bricks[0]) + " x " +
         std::to_string(cage.bricks[1]) + " x " + std::to_string(cage.bricks[2]) + " twenty-node bricks (" +
         std::to_string(cage.mesh.num_nodes()) + " nodes)");
  head << "# swept along the muscle's centreline and holding every vertex of its surface; the\n"
       << "# cage's volume is " << ratio << " times the surface's (" << cage.surface_volume << " cm^3).\n";
  w.text(head.str() +
         "#\n"
         "# A sag-then-contract clip like scenes/frog_sag.toml: the paper's linear muscle\n"
         "# (Chen & Zeltzer 1992), scaled to this muscle's size, hangs between its tendons\n"
         "# under gravity, then is switched on at t = 1.5 s and pulls taut. The surface\n"
         "# rides on the cage (free-form deformation).\n"
         "#\n"
         "# Run:   myofem render scene.toml -o frames/ --movie muscle.mp4\n"
         "#        myofem simulate scene.toml --csv muscle.csv --nset ORIGIN --stats\n"
         "#\n"
         "# Every value below may be edited (see the README's \"Scenes\"); `myofem info` checks it.\n");

  w.text("[mesh]");
  if (!paths.deck.empty()) {
    w.key("file", toml_string(paths.deck),
          "the cage: C3D20 bricks, cm; node sets ORIGIN, INSERTION, ALL" +
              std::string(muscle.bones.empty() ? "" : " and one per bone") + ", element set MUSCLE");
  } else {
    w.key("generator", "\"cage\"", "made from the surface as the scene loads (cached beside the scene)");
    w.key("surface", toml_string(paths.surface), "the muscle's surface, relative to this scene");
    w.key("unit", toml_string(job.unit.name), "the surface's length unit: mm, cm or m");
    w.key("bricks", "[" + std::to_string(cage.bricks[0]) + ", " + std::to_string(cage.bricks[1]) + ", " +
                        std::to_string(cage.bricks[2]) + "]",
          "across its width, across its thickness, along it");
    if (!muscle.bones.empty()) {
      std::string list = "[";
      for (std::size_t b = 0; b < muscle.bones.size(); ++b)
        list += (b ? ", " : "") + std::string("{ file = ") + toml_string(paths.bones[b]) +
                ", distance = " + number(muscle.bones[b].distance) + " }";
      w.key("attach", list + "]", "bones, and how near (cm) a node is held to each");
    }
  }
  w.text("");

  w.text("[material]");
  w.key("model", "\"linear\"", "the paper's linear elastic muscle (\"corotational\", \"neo_hookean\" hold under large rotations)");
  w.key("youngs_modulus", number(n.youngs_modulus),
        "dyne/cm^2: the paper's 1000 for its 6 cm frog, times " + number(n.fiber_length) +
            " cm / 6 cm (gravity strains it as much)");
  w.key("poisson_ratio", number(frog_poisson_ratio), "the paper's: nearly incompressible");
  w.key("density", number(n.density),
        "g/cm^3: the paper's 1.04 x surface volume / cage volume, so the cage weighs what the muscle does");
  w.text("");

  w.text("[gravity]");
  w.key("acceleration", vector3(n.gravity), "cm/s^2: 980 across the line of action, as near world -y (or -z) as that allows");
  w.text("");

  w.text("[damping]");
  w.key("mass", number(n.mass_damping), "1/s: Rayleigh; the frog clip's 2 / s, scaled to this size's natural frequencies");
  w.key("stiffness", number(n.stiffness_damping),
        "s: ten times the frog clip's 3e-4 s, scaled likewise: damps the bricks' high modes, which set the steps");
  w.text("");

  w.text("[muscle]");
  {
    std::ostringstream why;
    why << std::setprecision(3) << "dyne: the paper's specific tension 2.77e5 dyne/cm^2 (its frog: 2.77 N over 1 cm^2) x PCSA "
        << cage.surface_volume / n.fiber_length << " cm^2 (volume / fiber length)";
    w.key("max_isometric_force", number(n.max_isometric_force), why.str());
  }
  if (job.fiber_direction) {
    w.key("fiber_direction", vector3(*job.fiber_direction),
          "world direction: each brick's fibers along its natural direction nearest to it (--fiber-direction)");
    w.key("pennation_deg", number(std::round(muscle.fiber_angle_deg * 10.0) / 10.0),
          "deg: the mean angle between that direction and the bricks' fiber edges");
  } else {
    w.key("fiber_direction", "\"zeta\"", "the fibers run along the cage (its bricks' third natural direction)");
  }
  w.key("fiber_length", number(n.fiber_length), "cm: optimal fiber length, the surface's length along its centreline");
  w.key("max_shortening_velocity", "1.0", "optimal lengths per second, as the frog clip");
  w.key("force_velocity", "true", "Hill's force-velocity relation damps the fibers");
  w.key("activation", "[[0.0, 0.0], [1.5, 0.0], [1.55, 1.0]]", "[time s, activation]: relaxed, then on within 50 ms");
  w.text("");

  const auto tendon = [&](const std::string& name, const std::string& nset, const std::string& what,
                          const Eigen::Vector3d& direction, double rest, const std::string& rest_why, bool measure) {
    w.text("[[tendon]]");
    w.key("name", toml_string(name), "the tendon group's label in messages and CSVs");
    w.key("nset", toml_string(nset), what);
    w.key("direction", vector3(direction), "toward the anchor, along the line of action out of the cage");
    w.key("rest_length", number(rest), rest_why);
    if (measure) w.key("measure", "true", "its reaction is the muscle force in `simulate` CSVs");
    w.text("");
  };
  tendon("origin", origin_set, "the cage's end face where the line of action's largest coordinate grows", cage.origin_direction,
         n.tendon_rest_length, "cm: a twelfth of the muscle's length (the frog's 0.5 cm of 6 cm)", false);
  tendon("insertion", insertion_set, "the cage's other end face", cage.insertion_direction, n.tendon_rest_length,
         "cm: likewise", true);
  for (const BoneAttachment& bone : muscle.bones) {
    w.text("[[tendon]]");
    w.key("name", toml_string(bone.nset), "ties to the bone " + std::filesystem::path(bone.file).filename().string());
    {
      std::ostringstream what;
      what << std::setprecision(3) << "the " << bone.nodes.size() << " cage nodes within " << bone.distance
           << " cm of the bone";
      w.key("nset", toml_string(bone.nset), what.str());
    }
    w.key("direction", vector3(bone.direction), "from those nodes toward the bone, on average");
    w.key("rest_length", number(tie_length_fraction * n.fiber_length), "cm: short, so the ties hold the muscle to the bone");
    w.key("max_force", number(n.max_isometric_force), "dyne: the muscle's F0 for the set, stiff next to the muscle");
    w.text("");
  }

  w.text("[simulation]");
  w.key("duration", "3.0", "s: the sag until 1.5 s, then the contraction");
  w.key("output_interval", "0.01", "s between `simulate` CSV rows (frames follow [render] fps)");
  w.key("rtol", "1e-3", "CVODE's relative tolerance: far below a pixel at 1280x720");
  w.key("atol", number(1e-3 * std::max(1.0, n.fiber_length / 6.0)), "cm and cm/s: absolute tolerance, scaled with the size");
  w.text("");

  const auto surface = [&](const std::string& name, const std::string& file, const std::string& color, double specular,
                           bool embedded) {
    w.text("[[surface]]");
    w.key("name", toml_string(name), embedded ? "the muscle, as colliders would name it" : "a bone, drawn where it is");
    w.key("file", toml_string(file), "relative to this scene; any format assimp reads");
    w.key("scale", number(job.unit.to_cm), "file units to cm (" + job.unit.name + ")");
    w.key("color", color, "RGB in [0, 1]");
    w.key("specular", number(specular), "highlight strength");
    w.key("embedded", embedded ? "true" : "false",
          embedded ? "rides on the cage (every vertex lies inside a brick)" : "a fixed prop");
    w.text("");
  };
  surface("muscle", paths.surface, "[0.78, 0.30, 0.26]", 0.3, true);
  for (std::size_t b = 0; b < muscle.bones.size(); ++b)
    surface(muscle.bones[b].nset, paths.bones[b], "[0.90, 0.87, 0.78]", 0.2, false);

  w.text("[render]");
  w.key("fps", "30.0", "frames per second: 91 frames for the 3 s clip");
  w.key("width", "1280", "pixels");
  w.key("height", "720", "pixels");
  w.key("arrows", "true", "the paper's force arrows at the nodes");
  w.key("overlay", "true", "the time, the activation and the muscle force against time");
  w.text("# The camera frames the muscle by itself, up against gravity; a [camera] table");
  w.text("# with eye, target and up (cm) chooses another view.");
  return w.str();
}

}  // namespace myofem::cage
