#include "render/renderer.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "render/arrow_mesh.hpp"
#include "render/gl_handles.hpp"
#include "render/ground_plane.hpp"
#include "render/osmesa_context.hpp"
#include "render/render_error.hpp"
#include "render/shader_program.hpp"
#include "render/transforms.hpp"

// How the frame is put together, and why (llvmpipe, 2 cores, 4x MSAA):
// llvmpipe's multisampled path pays per sample for every rasterised fragment
// (depth, colour, and no early exit for occluded fragments), so only the
// surfaces, arrows and wireframe go through the multisampled framebuffer, and
// only within the scissor rectangle that bounds their projection. The
// background and the ground, which need no antialiasing (the ground's edge
// fades into the background), are drawn single-sampled into the output
// framebuffer; the resolve pass (shaders/resolve.*) then averages the samples
// and composites them over it, in one pass instead of a blit plus a blend.
// Measured on a 1280 x 720 frame of a ~1000-triangle muscle, 2 props, 56
// arrows and a wireframe over the ground (2-core build machine): 15 ms per
// frame, against 27 ms when the ground too is drawn multisampled.
//
// Other llvmpipe costs that shaped this file and the shaders: a loop over a
// uniform count, or an array indexed by a loop counter, runs several times
// slower than a loop with a constant bound (so the surface program is compiled
// per light count and shadow setting); both sides of an if are executed; small
// triangles cost setup each (so arrows get only as many facets as their size
// on screen needs); back faces would be shaded too (so they are culled).

namespace myofem::render {

namespace {

// interleaved vertex: position (3 floats, cm), normal (3 floats)
constexpr int floats_per_vertex = 6;
// shadow acne guards: slope-scaled depth offset in the shadow pass, and the
// receiver's lookup point moved this many shadow texels along its normal
constexpr float shadow_offset_factor = 2.0f;
constexpr float shadow_offset_units = 4.0f;
constexpr float shadow_normal_offset_texels = 1.5f;
constexpr int num_shadow_taps = 4;
// the ground fades to the background between these multiples of the scene radius
constexpr float ground_fade_start = 4.0f;
constexpr float ground_fade_end = 12.0f;
// the part of the ground that may be in shadow is widened by this many shadow
// texels (the filter's reach, the normal offset and rounding)
constexpr double shadow_reach_texels = 6.0;
// pixels added around the geometry's projected bounds (edge antialiasing, line width)
constexpr int scissor_margin = 2;
// texture units
constexpr GLint shadow_map_unit = 0;
constexpr GLint samples_unit = 1;

// what one glDrawElements call of the colour pass draws
enum class DrawKind {
  surface,          // a mesh or the arrows: surface.frag
  shadowed_ground,  // ground the key light's shadow may reach: ground.frag with shadow taps
  open_ground,      // ground no shadow reaches: ground.frag without taps
};

struct DrawItem {
  std::size_t first_index = 0;
  std::size_t num_indices = 0;
  Eigen::Vector3f color = Eigen::Vector3f::Zero();
  float specular = 0.0f;
  DrawKind kind = DrawKind::surface;
};

// the shadow casters' bounding sphere, or a stand-in around the camera target
struct SceneBounds {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
  double lowest = 0.0;  // smallest z of any caster vertex (+infinity without casters)
  bool has_casters = false;
};

// a rectangle of pixels in GL's convention (origin bottom left), for glScissor
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool is_empty() const { return width <= 0 || height <= 0; }
};

// the lights as the shaders take them
struct FrameLights {
  int num_lights = 0;
  int key_light = -1;  // 0 when the first light has the shadow map, -1 for none
  Eigen::Vector3d key_direction = Eigen::Vector3d::UnitZ();  // the key light's direction of travel
  std::array<float, 3 * Renderer::max_lights> toward{};    // unit vectors toward each light
  std::array<float, 3 * Renderer::max_lights> radiance{};  // linear RGB
};

// what the colour pass needs of the shadow pass
struct ShadowSetup {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();  // world -> shadow map texture coordinates
  float normal_offset = 0.0f;                            // cm
  int num_taps = 0;                                      // 0: no shadow this frame
};

struct SurfaceUniforms {
  GLint view_projection = -1;
  GLint shadow_matrix = -1;
  GLint shadow_normal_offset = -1;
  GLint camera_position = -1;
  GLint light_to = -1;
  GLint light_radiance = -1;
  GLint shadow_map = -1;
  GLint shadow_texel = -1;
  GLint ambient = -1;
  GLint albedo = -1;
  GLint specular = -1;
};

struct GroundUniforms {
  GLint view_projection = -1;
  GLint shadow_matrix = -1;
  GLint shadow_normal_offset = -1;
  GLint shadow_map = -1;
  GLint shadow_texel = -1;
  GLint lit_color = -1;
  GLint shadowed_color = -1;
  GLint fade = -1;
  GLint background = -1;
};

// the lights in the shaders' order: the key light (the first that casts
// shadows), if any, first, then the others in the frame's order
// a surface program compiled for one light count and shadow setting
struct SurfaceVariant {
  ShaderProgram program;
  SurfaceUniforms uniforms;
};

SurfaceUniforms find_surface_uniforms(const ShaderProgram& program) {
  SurfaceUniforms uniforms;
  uniforms.view_projection = program.uniform_location("u_view_projection");
  uniforms.shadow_matrix = program.uniform_location("u_shadow_matrix");
  uniforms.shadow_normal_offset = program.uniform_location("u_shadow_normal_offset");
  uniforms.camera_position = program.uniform_location("u_camera_position");
  uniforms.light_to = program.uniform_location("u_light_to");
  uniforms.light_radiance = program.uniform_location("u_light_radiance");
  uniforms.shadow_map = program.uniform_location("u_shadow_map");
  uniforms.shadow_texel = program.uniform_location("u_shadow_texel");
  uniforms.ambient = program.uniform_location("u_ambient");
  uniforms.albedo = program.uniform_location("u_albedo");
  uniforms.specular = program.uniform_location("u_specular");
  return uniforms;
}

// a ground program, with or without shadow taps
struct GroundVariant {
  GroundVariant(const ShaderSource& vertex, const ShaderSource& fragment, int num_taps)
      : program(vertex, fragment, "#define NUM_SHADOW_TAPS " + std::to_string(num_taps) + "\n") {
    uniforms.view_projection = program.uniform_location("u_view_projection");
    uniforms.shadow_matrix = program.uniform_location("u_shadow_matrix");
    uniforms.shadow_normal_offset = program.uniform_location("u_shadow_normal_offset");
    uniforms.shadow_map = program.uniform_location("u_shadow_map");
    uniforms.shadow_texel = program.uniform_location("u_shadow_texel");
    uniforms.lit_color = program.uniform_location("u_lit_color");
    uniforms.shadowed_color = program.uniform_location("u_shadowed_color");
    uniforms.fade = program.uniform_location("u_fade");
    uniforms.background = program.uniform_location("u_background");
  }
  ShaderProgram program;
  GroundUniforms uniforms;
};

FrameLights gather_lights(const std::vector<Light>& frame_lights) {
  FrameLights lights;
  lights.num_lights = static_cast<int>(frame_lights.size());
  const auto key = std::find_if(frame_lights.begin(), frame_lights.end(),
                                [](const Light& light) { return light.casts_shadow; });
  std::vector<const Light*> order;
  if (key != frame_lights.end()) order.push_back(&*key);
  for (const Light& light : frame_lights) {
    if (key == frame_lights.end() || &light != &*key) order.push_back(&light);
  }
  for (int light = 0; light < lights.num_lights; ++light) {
    const Light& source = *order[light];
    const Eigen::Vector3f toward = (-source.direction.normalized()).cast<float>();
    const Eigen::Vector3f radiance = (source.intensity * source.color).cast<float>();
    std::copy(toward.data(), toward.data() + 3, lights.toward.begin() + 3 * light);
    std::copy(radiance.data(), radiance.data() + 3, lights.radiance.begin() + 3 * light);
  }
  lights.key_light = key != frame_lights.end() ? 0 : -1;
  lights.key_direction = key != frame_lights.end() ? key->direction : Eigen::Vector3d::UnitZ();
  return lights;
}

// the inverse of shaders/surface.frag's to_display (gamma 2)
Eigen::Vector3f display_to_linear(const Eigen::Vector3f& display) {
  return display.cwiseMax(0.0f).cwiseMin(1.0f).cwiseAbs2();
}

// shaders/surface.frag's to_display
Eigen::Vector3f linear_to_display(const Eigen::Vector3f& linear) {
  return linear.cwiseMax(0.0f).cwiseMin(1.0f).cwiseSqrt();
}

// appends the rectangle as two triangles of normal +z
void append_ground_rect(const GroundRect& rect, float height, std::vector<float>& vertices,
                        std::vector<std::uint32_t>& indices) {
  if (rect.is_empty()) return;
  const auto base = static_cast<std::uint32_t>(vertices.size() / floats_per_vertex);
  const double corners[4][2] = {{rect.x0, rect.y0}, {rect.x1, rect.y0}, {rect.x1, rect.y1}, {rect.x0, rect.y1}};
  for (const auto& corner : corners) {
    vertices.insert(vertices.end(),
                    {static_cast<float>(corner[0]), static_cast<float>(corner[1]), height, 0.0f, 0.0f, 1.0f});
  }
  indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// the pixels that the points (3 floats each, `stride` floats apart) can cover,
// with a margin; the whole image when a point is at or behind the eye
class PixelBounds {
 public:
  PixelBounds(const Eigen::Matrix4d& camera_matrix, int width, int height)
      : m_matrix(camera_matrix), m_width(width), m_height(height) {}

  void add(const std::vector<float>& points, std::size_t num_points, std::size_t stride) {
    for (std::size_t point = 0; point < num_points && !m_whole; ++point) {
      const float* position = points.data() + stride * point;
      const Eigen::Vector4d clip = m_matrix * Eigen::Vector4d(position[0], position[1], position[2], 1.0);
      if (!(clip.w() > 1e-9)) {
        m_whole = true;
        return;
      }
      const double x = 0.5 * (clip.x() / clip.w() + 1.0) * m_width;
      const double y = 0.5 * (clip.y() / clip.w() + 1.0) * m_height;
      m_low = m_low.cwiseMin(Eigen::Vector2d(x, y));
      m_high = m_high.cwiseMax(Eigen::Vector2d(x, y));
    }
  }
  void cover_everything() { m_whole = true; }

  PixelRect rect() const {
    if (m_whole) return {0, 0, m_width, m_height};
    if (!(m_high.x() >= m_low.x() && m_high.y() >= m_low.y())) return {};
    const double x0 = std::clamp(std::floor(m_low.x()) - scissor_margin, 0.0, static_cast<double>(m_width));
    const double y0 = std::clamp(std::floor(m_low.y()) - scissor_margin, 0.0, static_cast<double>(m_height));
    const double x1 = std::clamp(std::ceil(m_high.x()) + scissor_margin, 0.0, static_cast<double>(m_width));
    const double y1 = std::clamp(std::ceil(m_high.y()) + scissor_margin, 0.0, static_cast<double>(m_height));
    return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)};
  }

 private:
  Eigen::Matrix4d m_matrix;
  int m_width;
  int m_height;
  bool m_whole = false;
  Eigen::Vector2d m_low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d m_high = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
};

void set_matrix(GLint location, const Eigen::Matrix4d& matrix) {
  const Eigen::Matrix4f single = matrix.cast<float>();  // column-major, as GL wants
  glUniformMatrix4fv(location, 1, GL_FALSE, single.data());
}

void set_vector(GLint location, const Eigen::Vector3f& vector) {
  glUniform3f(location, vector.x(), vector.y(), vector.z());
}

void draw_indexed(const DrawItem& item) {
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(item.num_indices), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(item.first_index * sizeof(std::uint32_t)));
}

void check_framebuffer(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("OpenGL: the ") + which + " framebuffer is incomplete (status " +
                      std::to_string(status) + ")");
  }
}

GlRenderbuffer make_renderbuffer(GLenum format, int samples, int width, int height) {
  GlRenderbuffer renderbuffer = make_gl_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer.get());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  }
  return renderbuffer;
}

// uploads `data` into `buffer`, growing it (by doubling) only when too small
template <typename Value>
void upload(GLenum target, const GlBuffer& buffer, std::size_t& capacity_bytes, const std::vector<Value>& data) {
  glBindBuffer(target, buffer.get());
  const std::size_t bytes = data.size() * sizeof(Value);
  if (bytes > capacity_bytes) {
    capacity_bytes = std::max(bytes, 2 * capacity_bytes);
    glBufferData(target, static_cast<GLsizeiptr>(capacity_bytes), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data.data());
}

void validate_mesh(const SurfaceMesh& mesh, std::size_t index) {
  const std::string which = "mesh " + std::to_string(index) + ": ";
  if (mesh.normals.size() != mesh.positions.size()) {
    throw std::invalid_argument(which + std::to_string(mesh.normals.size()) + " normals for " +
                                std::to_string(mesh.positions.size()) + " positions");
  }
  if (mesh.triangles.size() % 3 != 0) {
    throw std::invalid_argument(which + "triangle index count " + std::to_string(mesh.triangles.size()) +
                                " is not a multiple of 3");
  }
  for (const std::uint32_t vertex : mesh.triangles) {
    if (vertex >= mesh.positions.size()) {
      throw std::invalid_argument(which + "triangle index " + std::to_string(vertex) + " out of range (" +
                                  std::to_string(mesh.positions.size()) + " vertices)");
    }
  }
}

void validate_frame(const Frame& frame) {
  if (frame.lights.size() > static_cast<std::size_t>(Renderer::max_lights)) {
    throw std::invalid_argument("frame: " + std::to_string(frame.lights.size()) + " lights, at most " +
                                std::to_string(Renderer::max_lights));
  }
  for (const Light& light : frame.lights) {
    if (!(light.direction.norm() > 0.0)) throw std::invalid_argument("frame: a light has a zero direction");
  }
  for (std::size_t index = 0; index < frame.meshes.size(); ++index) validate_mesh(frame.meshes[index], index);
  if (!frame.arrows.empty() && !(frame.arrow_radius > 0.0f)) {
    throw std::invalid_argument("frame: arrow_radius must be positive");
  }
}

}  // namespace

struct Renderer::Impl {
  // the context is declared first, so it is destroyed after every GL object
  OsMesaContext context;
  int width = 0;
  int height = 0;
  int samples = 1;

  // shader sources, read once; the surface programs are compiled on first use
  // for each light count and shadow setting
  ShaderSource surface_vertex;
  ShaderSource surface_fragment;
  ShaderSource ground_fragment;
  std::array<std::unique_ptr<SurfaceVariant>, 2 * (max_lights + 1)> surface_variants;
  GroundVariant open_ground;
  GroundVariant shadowed_ground;
  ShaderProgram shadow_program;
  ShaderProgram line_program;
  std::unique_ptr<ShaderProgram> resolve_program;  // with multisampling only
  GLint shadow_light_view_projection = -1;
  GLint line_view_projection = -1;
  GLint line_color = -1;
  GLint resolve_samples = -1;

  // the output: background and ground are drawn here single-sampled, then the
  // multisampled surfaces are resolved over them (with samples == 1 everything
  // is drawn here directly, using its depth buffer)
  GlRenderbuffer output_color;
  GlRenderbuffer output_depth;
  GlFramebuffer output_framebuffer;
  GlTexture multisample_color;
  GlRenderbuffer multisample_depth;
  GlFramebuffer multisample_framebuffer;
  GlVertexArray empty_vertex_array;  // the resolve pass has no vertex attributes

  GlTexture shadow_depth;
  GlFramebuffer shadow_framebuffer;

  // geometry, re-filled every frame into buffers that only grow
  GlVertexArray surface_vertex_array;
  GlBuffer surface_vertices;
  GlBuffer surface_indices;
  std::size_t surface_vertices_capacity = 0;
  std::size_t surface_indices_capacity = 0;
  GlVertexArray line_vertex_array;
  GlBuffer line_vertices;
  std::size_t line_vertices_capacity = 0;

  // CPU staging, kept to avoid reallocating every frame
  std::vector<float> vertex_data;
  std::vector<std::uint32_t> index_data;
  std::vector<float> line_data;
  std::vector<DrawItem> draws;
  std::size_t num_caster_vertices = 0;  // the casters come first in vertex_data ...
  std::size_t num_caster_indices = 0;   // ... and in index_data
  std::vector<std::uint8_t> readback;

  Impl(int width_, int height_, const std::string& shader_dir, int msaa_samples);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    // the GL objects below must be deleted in this context, not in whichever is current
    try {
      context.make_current();
    } catch (...) {
      // nothing more can be done in a destructor; the context goes with its objects
    }
  }

  void find_uniforms();
  SurfaceVariant& surface_variant(int num_lights, bool shadowed);
  void create_framebuffers();
  void create_shadow_map();
  void create_vertex_arrays();

  void append_mesh(const SurfaceMesh& mesh);
  SceneBounds append_casters(const Frame& frame);
  void append_ground(const Frame& frame, const SceneBounds& bounds, const FrameLights& lights);
  ShadowSetup draw_shadow_map(const SceneBounds& bounds, const FrameLights& lights);
  void draw_surfaces(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const FrameLights& lights,
                     const ShadowSetup& shadow);
  void draw_ground(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const SceneBounds& bounds,
                   const FrameLights& lights, const ShadowSetup& shadow);
  void draw_lines(const Frame& frame, const Eigen::Matrix4d& camera_matrix);
  void resolve(const PixelRect& rect);
  void read_image(RgbImage& image);
  void draw(const Frame& frame, RgbImage& image);
};

Renderer::Impl::Impl(int width_, int height_, const std::string& shader_dir, int msaa_samples)
    : context(),
      width(width_),
      height(height_),
      samples(std::max(1, msaa_samples)),
      surface_vertex(load_shader_source(shader_dir + "/surface.vert")),
      surface_fragment(load_shader_source(shader_dir + "/surface.frag")),
      ground_fragment(load_shader_source(shader_dir + "/ground.frag")),
      open_ground(surface_vertex, ground_fragment, 0),
      shadowed_ground(surface_vertex, ground_fragment, num_shadow_taps),
      shadow_program(shader_dir + "/shadow.vert", shader_dir + "/shadow.frag"),
      line_program(shader_dir + "/line.vert", shader_dir + "/line.frag") {
  GLint max_size = 0;
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (width > max_size || height > max_size) {
    throw std::invalid_argument("renderer: image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds GL's limit of " + std::to_string(max_size));
  }
  if (samples > max_samples) {
    throw std::invalid_argument("renderer: " + std::to_string(samples) + " MSAA samples requested, GL allows " +
                                std::to_string(max_samples));
  }
  if (samples > 1) {
    resolve_program = std::make_unique<ShaderProgram>(load_shader_source(shader_dir + "/resolve.vert"),
                                                      load_shader_source(shader_dir + "/resolve.frag"),
                                                      "#define NUM_SAMPLES " + std::to_string(samples) + "\n");
  }
  // the surface program for the default lights now, so that a shader that
  // does not compile fails here rather than at the first frame
  surface_variant(2, true);
  find_uniforms();
  create_framebuffers();
  create_shadow_map();
  create_vertex_arrays();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("setting up the renderer");
}

void Renderer::Impl::find_uniforms() {
  shadow_light_view_projection = shadow_program.uniform_location("u_light_view_projection");
  line_view_projection = line_program.uniform_location("u_view_projection");
  line_color = line_program.uniform_location("u_color");
  if (resolve_program) resolve_samples = resolve_program->uniform_location("u_samples");
}

SurfaceVariant& Renderer::Impl::surface_variant(int num_lights, bool shadowed) {
  std::unique_ptr<SurfaceVariant>& variant = surface_variants[2 * num_lights + (shadowed ? 1 : 0)];
  if (!variant) {
    const std::string defines = "#define NUM_LIGHTS " + std::to_string(num_lights) + "\n#define NUM_SHADOW_TAPS " +
                                std::to_string(shadowed ? num_shadow_taps : 0) + "\n";
    ShaderProgram program(surface_vertex, surface_fragment, defines);
    const SurfaceUniforms uniforms = find_surface_uniforms(program);
    variant = std::make_unique<SurfaceVariant>(SurfaceVariant{std::move(program), uniforms});
  }
  return *variant;
}

void Renderer::Impl::create_framebuffers() {
  output_color = make_renderbuffer(GL_RGBA8, 1, width, height);
  output_depth = make_renderbuffer(GL_DEPTH_COMPONENT24, 1, width, height);
  output_framebuffer = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, output_color.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, output_depth.get());
  check_framebuffer("output");
  if (samples == 1) return;

  // the colour samples are a texture, so that resolve.frag can fetch them
  multisample_color = make_gl_texture();
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_color.get());
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  multisample_depth = make_renderbuffer(GL_DEPTH_COMPONENT24, samples, width, height);
  multisample_framebuffer = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, multisample_framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, multisample_color.get(),
                         0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, multisample_depth.get());
  check_framebuffer("multisample");
}

void Renderer::Impl::create_shadow_map() {
  shadow_depth = make_gl_texture();
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
  glBindTexture(GL_TEXTURE_2D, shadow_depth.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow_map_size, shadow_map_size, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  // hardware depth compare with bilinear filtering: each lookup is a 2 x 2 PCF
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  // outside the map nothing casts a shadow: the border is at the far plane
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat far_border[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far_border);

  shadow_framebuffer = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth.get(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_framebuffer("shadow map");
}

void Renderer::Impl::create_vertex_arrays() {
  surface_vertex_array = make_gl_vertex_array();
  surface_vertices = make_gl_buffer();
  surface_indices = make_gl_buffer();
  glBindVertexArray(surface_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, surface_vertices.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, surface_indices.get());
  const GLsizei stride = floats_per_vertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));

  line_vertex_array = make_gl_vertex_array();
  line_vertices = make_gl_buffer();
  glBindVertexArray(line_vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);

  empty_vertex_array = make_gl_vertex_array();
  glBindVertexArray(0);
}

void Renderer::Impl::append_mesh(const SurfaceMesh& mesh) {
  const auto base = static_cast<std::uint32_t>(vertex_data.size() / floats_per_vertex);
  for (std::size_t vertex = 0; vertex < mesh.positions.size(); ++vertex) {
    const Eigen::Vector3f& position = mesh.positions[vertex];
    const Eigen::Vector3f& normal = mesh.normals[vertex];
    vertex_data.insert(vertex_data.end(),
                       {position.x(), position.y(), position.z(), normal.x(), normal.y(), normal.z()});
  }
  DrawItem item;
  item.first_index = index_data.size();
  item.num_indices = mesh.triangles.size();
  item.color = mesh.color;
  item.specular = mesh.specular;
  // wind every triangle counter-clockwise seen from the side its vertex
  // normals point to, so back faces can be culled (llvmpipe's multisampled
  // path shades hidden fragments too: culling halves a closed surface's cost)
  for (std::size_t corner = 0; corner < mesh.triangles.size(); corner += 3) {
    const std::uint32_t a = mesh.triangles[corner];
    std::uint32_t b = mesh.triangles[corner + 1];
    std::uint32_t c = mesh.triangles[corner + 2];
    const Eigen::Vector3f face_normal =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    if (face_normal.dot(mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) < 0.0f) std::swap(b, c);
    index_data.insert(index_data.end(), {base + a, base + b, base + c});
  }
  if (item.num_indices > 0) draws.push_back(item);
}

SceneBounds Renderer::Impl::append_casters(const Frame& frame) {
  vertex_data.clear();
  index_data.clear();
  draws.clear();
  for (const SurfaceMesh& mesh : frame.meshes) append_mesh(mesh);
  if (!frame.arrows.empty()) {
    const int num_sides = arrow_num_sides(frame.arrows, frame.arrow_radius, frame.camera, height);
    append_mesh(build_arrow_mesh(frame.arrows, frame.arrow_radius, frame.arrow_color, num_sides));
  }
  num_caster_vertices = vertex_data.size() / floats_per_vertex;
  num_caster_indices = index_data.size();

  // bounding sphere: the box's centre and half diagonal
  Eigen::AlignedBox3d box;
  for (std::size_t offset = 0; offset < vertex_data.size(); offset += floats_per_vertex) {
    box.extend(Eigen::Vector3d(vertex_data[offset], vertex_data[offset + 1], vertex_data[offset + 2]));
  }
  SceneBounds bounds;
  bounds.has_casters = num_caster_indices > 0 && !box.isEmpty();
  if (bounds.has_casters) {
    bounds.centre = box.center();
    bounds.radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
    bounds.lowest = box.min().z();
  } else {
    bounds.centre = frame.camera.target;
    bounds.radius = std::max(0.25 * (frame.camera.eye - frame.camera.target).norm(), 1e-3);
    bounds.lowest = std::numeric_limits<double>::infinity();
  }
  return bounds;
}

void Renderer::Impl::append_ground(const Frame& frame, const SceneBounds& bounds, const FrameLights& lights) {
  // the plane within the far plane of the eye and within the fade radius of
  // the scene (beyond it the ground has the background's colour): the part the
  // key light's shadow may reach, and the rest in up to four strips around it
  const double far_reach = frame.camera.far_plane;
  const double fade_reach = ground_fade_end * bounds.radius;
  const Eigen::Vector3d& eye = frame.camera.eye;
  const Eigen::Vector3d& centre = bounds.centre;
  const GroundRect whole =
      intersection({eye.x() - far_reach, eye.y() - far_reach, eye.x() + far_reach, eye.y() + far_reach},
                   {centre.x() - fade_reach, centre.y() - fade_reach, centre.x() + fade_reach, centre.y() + fade_reach});
  if (whole.is_empty()) return;
  GroundRect reach;
  if (lights.key_light >= 0) {
    // the filter reaches about two texels; the light's texels stretch by 1 / cos(incidence) on the ground
    const Eigen::Vector3d& direction = lights.key_direction;
    const double texel = 2.0 * bounds.radius / shadow_map_size;
    const double margin = shadow_reach_texels * texel / std::max(std::abs(direction.normalized().z()), 1e-6);
    const Eigen::Map<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<>> casters(
        vertex_data.data(), 3, static_cast<Eigen::Index>(num_caster_vertices), Eigen::OuterStride<>(floats_per_vertex));
    reach = intersection(shadow_reach(direction, casters, frame.ground_height, margin), whole);
  }
  const float height = frame.ground_height;

  DrawItem shadowed;
  shadowed.kind = DrawKind::shadowed_ground;
  shadowed.first_index = index_data.size();
  append_ground_rect(reach, height, vertex_data, index_data);
  shadowed.num_indices = index_data.size() - shadowed.first_index;
  if (shadowed.num_indices > 0) draws.push_back(shadowed);

  DrawItem open;
  open.kind = DrawKind::open_ground;
  open.first_index = index_data.size();
  for (const GroundRect& strip : ground_around(whole, reach)) append_ground_rect(strip, height, vertex_data, index_data);
  open.num_indices = index_data.size() - open.first_index;
  if (open.num_indices > 0) draws.push_back(open);
}

ShadowSetup Renderer::Impl::draw_shadow_map(const SceneBounds& bounds, const FrameLights& lights) {
  ShadowSetup shadow;
  if (lights.key_light < 0) return shadow;
  const Eigen::Matrix4d light_matrix =
      shadow_view_projection(lights.key_direction, bounds.centre, bounds.radius);
  // clip space [-1, 1] -> texture space [0, 1]
  Eigen::Matrix4d to_texture = Eigen::Matrix4d::Identity();
  to_texture.topLeftCorner<3, 3>() *= 0.5;
  to_texture.topRightCorner<3, 1>().setConstant(0.5);
  shadow.matrix = to_texture * light_matrix;
  shadow.normal_offset = static_cast<float>(shadow_normal_offset_texels * 2.0 * bounds.radius / shadow_map_size);
  shadow.num_taps = num_shadow_taps;

  glBindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer.get());
  glViewport(0, 0, shadow_map_size, shadow_map_size);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(shadow_offset_factor, shadow_offset_units);
  shadow_program.use();
  set_matrix(shadow_light_view_projection, light_matrix);
  glBindVertexArray(surface_vertex_array.get());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(num_caster_indices), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  return shadow;
}

void Renderer::Impl::draw_surfaces(const Frame& frame, const Eigen::Matrix4d& camera_matrix,
                                   const FrameLights& lights, const ShadowSetup& shadow) {
  const SurfaceVariant& variant = surface_variant(lights.num_lights, shadow.num_taps > 0);
  const SurfaceUniforms& uniforms = variant.uniforms;
  variant.program.use();
  set_matrix(uniforms.view_projection, camera_matrix);
  set_matrix(uniforms.shadow_matrix, shadow.matrix);
  glUniform1f(uniforms.shadow_normal_offset, shadow.normal_offset);
  set_vector(uniforms.camera_position, frame.camera.eye.cast<float>());
  if (lights.num_lights > 0) {
    glUniform3fv(uniforms.light_to, lights.num_lights, lights.toward.data());
    glUniform3fv(uniforms.light_radiance, lights.num_lights, lights.radiance.data());
  }
  glUniform1i(uniforms.shadow_map, shadow_map_unit);
  glUniform2f(uniforms.shadow_texel, 1.0f / shadow_map_size, 1.0f / shadow_map_size);
  set_vector(uniforms.ambient, frame.ambient);
  glBindVertexArray(surface_vertex_array.get());
  for (const DrawItem& item : draws) {
    if (item.kind != DrawKind::surface) continue;
    set_vector(uniforms.albedo, display_to_linear(item.color));
    glUniform1f(uniforms.specular, item.specular);
    draw_indexed(item);
  }
}

void Renderer::Impl::draw_ground(const Frame& frame, const Eigen::Matrix4d& camera_matrix, const SceneBounds& bounds,
                                 const FrameLights& lights, const ShadowSetup& shadow) {
  // the ground's normal is +z: its lit and shadowed colours are the same everywhere
  const Eigen::Vector3f albedo = display_to_linear(frame.ground_color);
  Eigen::Vector3f shadowed = frame.ambient.cwiseProduct(albedo);
  Eigen::Vector3f lit = shadowed;
  for (int light = 0; light < lights.num_lights; ++light) {
    const float cosine = std::max(lights.toward[3 * light + 2], 0.0f);
    const Eigen::Map<const Eigen::Vector3f> radiance(&lights.radiance[3 * light]);
    const Eigen::Vector3f term = cosine * radiance.cwiseProduct(albedo);
    lit += term;
    if (light != lights.key_light) shadowed += term;
  }
  const auto radius = static_cast<float>(bounds.radius);
  glBindVertexArray(surface_vertex_array.get());
  for (const DrawItem& item : draws) {
    if (item.kind == DrawKind::surface) continue;
    const bool with_taps = item.kind == DrawKind::shadowed_ground && shadow.num_taps > 0;
    const GroundVariant& variant = with_taps ? shadowed_ground : open_ground;
    const GroundUniforms& uniforms = variant.uniforms;
    variant.program.use();
    set_matrix(uniforms.view_projection, camera_matrix);
    set_matrix(uniforms.shadow_matrix, shadow.matrix);
    glUniform1f(uniforms.shadow_normal_offset, shadow.normal_offset);
    glUniform1i(uniforms.shadow_map, shadow_map_unit);
    glUniform2f(uniforms.shadow_texel, 1.0f / shadow_map_size, 1.0f / shadow_map_size);
    set_vector(uniforms.lit_color, linear_to_display(lit));
    set_vector(uniforms.shadowed_color, linear_to_display(shadowed));
    glUniform4f(uniforms.fade, static_cast<float>(bounds.centre.x()), static_cast<float>(bounds.centre.y()),
                ground_fade_start * radius, ground_fade_end * radius);
    set_vector(uniforms.background, frame.background);
    draw_indexed(item);
  }
}

void Renderer::Impl::draw_lines(const Frame& frame, const Eigen::Matrix4d& camera_matrix) {
  if (line_data.empty()) return;
  line_program.use();
  set_matrix(line_view_projection, camera_matrix);
  set_vector(line_color, frame.wireframe_color);
  glBindVertexArray(line_vertex_array.get());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_data.size() / 3));
}

void Renderer::Impl::resolve(const PixelRect& rect) {
  // the mean of the samples, premultiplied, over the output: dst = src + (1 - src_alpha) dst
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer.get());
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x, rect.y, rect.width, rect.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  resolve_program->use();
  glActiveTexture(GL_TEXTURE0 + samples_unit);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, multisample_color.get());
  glUniform1i(resolve_samples, samples_unit);
  glBindVertexArray(empty_vertex_array.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
}

void Renderer::Impl::read_image(RgbImage& image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, output_framebuffer.get());
  readback.resize(4 * static_cast<std::size_t>(width) * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("drawing a frame");

  // GL's rows run bottom to top; RgbImage's top to bottom
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* source = readback.data() + 4 * static_cast<std::size_t>(height - 1 - row) * width;
    std::uint8_t* target = image.pixels.data() + 3 * static_cast<std::size_t>(row) * width;
    for (int column = 0; column < width; ++column) {
      target[3 * column + 0] = source[4 * column + 0];
      target[3 * column + 1] = source[4 * column + 1];
      target[3 * column + 2] = source[4 * column + 2];
    }
  }
}

void Renderer::Impl::draw(const Frame& frame, RgbImage& image) {
  validate_frame(frame);
  const Eigen::Matrix4d camera_matrix = view_projection(frame.camera, width, height);
  context.make_current();

  // 1. geometry: meshes and arrows (the shadow casters, first), then the ground and the wireframe
  FrameLights lights = gather_lights(frame.lights);
  const SceneBounds bounds = append_casters(frame);
  if (!bounds.has_casters) lights.key_light = -1;
  if (frame.ground) append_ground(frame, bounds, lights);
  line_data.clear();
  double lowest = bounds.lowest;
  for (const auto& [start, end] : frame.wireframe_lines) {
    line_data.insert(line_data.end(), {start.x(), start.y(), start.z(), end.x(), end.y(), end.z()});
    lowest = std::min({lowest, static_cast<double>(start.z()), static_cast<double>(end.z())});
  }
  // with everything and the eye above the ground, the ground hides nothing
  // and can be drawn first, single-sampled, without depth test
  const bool ground_underneath =
      frame.ground && lowest >= frame.ground_height && frame.camera.eye.z() > frame.ground_height;
  const bool ground_in_depth_pass = frame.ground && !ground_underneath;

  // 2. upload
  glBindVertexArray(surface_vertex_array.get());
  upload(GL_ARRAY_BUFFER, surface_vertices, surface_vertices_capacity, vertex_data);
  upload(GL_ELEMENT_ARRAY_BUFFER, surface_indices, surface_indices_capacity, index_data);
  if (!line_data.empty()) upload(GL_ARRAY_BUFFER, line_vertices, line_vertices_capacity, line_data);

  // 3. shadow pass
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
  const ShadowSetup shadow = draw_shadow_map(bounds, lights);
  glBindTexture(GL_TEXTURE_2D, shadow_depth.get());

  // 4. background and the ground underneath everything, single-sampled
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer.get());
  glViewport(0, 0, width, height);
  glClearColor(frame.background.x(), frame.background.y(), frame.background.z(), 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | (samples == 1 ? GL_DEPTH_BUFFER_BIT : 0));
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  if (ground_underneath) {
    glDisable(GL_DEPTH_TEST);
    draw_ground(frame, camera_matrix, bounds, lights, shadow);
  }

  // 5. surfaces, arrows and wireframe with depth test: multisampled within
  // the pixels they can cover, then resolved over the output
  PixelRect rect{0, 0, width, height};
  if (samples > 1) {
    PixelBounds pixels(camera_matrix, width, height);
    pixels.add(vertex_data, num_caster_vertices, floats_per_vertex);
    pixels.add(line_data, line_data.size() / 3, 3);
    if (ground_in_depth_pass) pixels.cover_everything();
    rect = pixels.rect();
    if (rect.is_empty()) {
      read_image(image);
      return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, multisample_framebuffer.get());
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, rect.y, rect.width, rect.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // surfaces sit a little behind their exact depth, so wireframe lines on them show
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  draw_surfaces(frame, camera_matrix, lights, shadow);
  if (ground_in_depth_pass) draw_ground(frame, camera_matrix, bounds, lights, shadow);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
  draw_lines(frame, camera_matrix);
  glBindVertexArray(0);
  if (samples > 1) resolve(rect);

  // 6. read back
  read_image(image);
}

Renderer::Renderer(int width, int height, const std::string& shader_dir, int msaa_samples) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("renderer: image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " must be positive");
  }
  if (msaa_samples < 0) throw std::invalid_argument("renderer: msaa_samples must not be negative");
  m_impl = std::make_unique<Impl>(width, height, shader_dir, msaa_samples);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

RgbImage Renderer::render(const Frame& frame) {
  RgbImage image;
  render(frame, image);
  return image;
}

void Renderer::render(const Frame& frame, RgbImage& image) {
  if (!m_impl) throw std::logic_error("renderer: used after being moved from");
  m_impl->draw(frame, image);
}

int Renderer::width() const { return m_impl->width; }
int Renderer::height() const { return m_impl->height; }
int Renderer::msaa_samples() const { return m_impl->samples; }

}  // namespace myofem::render
