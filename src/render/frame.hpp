#pragma once
/// @file frame.hpp
/// What one movie frame shows: the camera, the lights, the surfaces, the force
/// arrows, the optional FEM wireframe and what is drawn over the image. A Frame is plain data; the Renderer
/// draws it and keeps nothing of it.
///
/// Conventions: world units are cm; +z is up (the scenes' gravity points to
/// -z), so the ground is the plane z = ground_height. Colours are display
/// values in [0, 1] (gamma 2, close to sRGB): a surface of colour c lit
/// head-on by a light of intensity 1 shows as c; the background shows exactly
/// as given. Light colours and the ambient term are linear.

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

#include "render/overlay.hpp"
#include "render/rgb_image.hpp"

namespace myofem::render {

/// A perspective pinhole camera.
struct Camera {
  Eigen::Vector3d eye{0.0, -20.0, 10.0};    ///< position, cm
  Eigen::Vector3d target{0.0, 0.0, 0.0};    ///< the point at the centre of the image, cm
  Eigen::Vector3d up{0.0, 0.0, 1.0};        ///< shows as up in the image; need not be unit or orthogonal
  double fov_y_deg = 35.0;                  ///< vertical field of view, degrees
  double near_plane = 0.1;                  ///< near clip distance, cm
  double far_plane = 1000.0;                ///< far clip distance, cm (the ground extends this far)
};

/// A directional light.
struct Light {
  /// The direction the light travels (from the light toward the scene), need
  /// not be unit: {0, 0, -1} shines straight down.
  Eigen::Vector3d direction{0.0, 0.0, -1.0};
  Eigen::Vector3d color{1.0, 1.0, 1.0};  ///< linear RGB, multiplied by intensity
  double intensity = 1.0;
  /// Whether this light casts shadows. The renderer keeps one shadow map: only
  /// the first light with casts_shadow set casts them (the key light).
  bool casts_shadow = true;
};

/// A triangle surface with per-vertex normals, drawn in one colour or with a
/// colour per vertex (a field). The renderer winds each triangle by its
/// vertex normals and culls back faces: a surface shows from the side its
/// normals point to (a closed surface with outward normals, from outside).
struct SurfaceMesh {
  std::vector<Eigen::Vector3f> positions;  ///< #vertices, cm
  std::vector<Eigen::Vector3f> normals;    ///< #vertices, need not be unit (same size as positions)
  std::vector<std::uint32_t> triangles;    ///< 3 per triangle, indices into positions, any winding
  Eigen::Vector3f color{0.8f, 0.3f, 0.3f};  ///< display RGB in [0, 1]
  float specular = 0.2f;                    ///< Blinn-Phong specular weight, 0 = matte
  /// #vertices display RGB in [0, 1], interpolated across the triangles; empty: `color` everywhere
  std::vector<Eigen::Vector3f> colors;
  /// #vertices directions of the fibers under the surface (any length; zero:
  /// none there), for an anisotropic highlight along them; empty: none
  std::vector<Eigen::Vector3f> fiber_directions;
  /// Weight of the fiber highlight in [0, 1]: it replaces that much of the
  /// Blinn-Phong highlight (its strength is `specular`'s).
  float fiber_highlight = 0.0f;
};

/// A force arrow: a cylinder shaft and a cone head from `origin` along `vector`.
struct Arrow {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  ///< tail, cm
  Eigen::Vector3f vector = Eigen::Vector3f::Zero();  ///< tail to tip, cm (its length is the arrow's length)
};

/// A key light from above, front-left (casts shadows) and a weaker fill light
/// from the right (no shadows): the default of Frame::lights.
std::vector<Light> default_lights();

/// Everything one image shows.
struct Frame {
  Camera camera;
  /// Directional lights, at most Renderer::max_lights; the first that casts
  /// shadows is the key light. Empty: only the ambient term lights the scene.
  std::vector<Light> lights = default_lights();
  Eigen::Vector3f background{0.86f, 0.88f, 0.91f};  ///< display RGB of empty pixels
  Eigen::Vector3f ambient{0.18f, 0.18f, 0.2f};       ///< linear RGB irradiance added to every surface
  bool ground = true;                                ///< draw the ground plane z = ground_height
  float ground_height = 0.0f;                        ///< cm
  Eigen::Vector3f ground_color{0.72f, 0.72f, 0.70f};  ///< display RGB; fades to background far away
  std::vector<SurfaceMesh> meshes;
  std::vector<Arrow> arrows;
  Eigen::Vector3f arrow_color{0.95f, 0.6f, 0.1f};  ///< display RGB
  float arrow_radius = 0.04f;                      ///< shaft radius, cm (the head is wider, see arrow_mesh.hpp)
  /// FEM wireframe segments (end points, cm), drawn as 1-pixel lines in front of coincident surfaces.
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> wireframe_lines;
  Eigen::Vector3f wireframe_color{0.1f, 0.1f, 0.12f};  ///< display RGB
  /// A contact shadow on the ground: a soft darkening below the casters,
  /// strongest where they touch it, gone at a tenth of the scene's radius above it.
  bool contact_shadow = false;
  /// Text, a plot and a colour bar drawn over the image (overlay.hpp).
  Overlay overlay;
};

}  // namespace myofem::render
