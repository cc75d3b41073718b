#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/arrow_pass.hpp"
#include "render/canvas.hpp"
#include "render/color_bar_pass.hpp"
#include "render/contact_shadow_pass.hpp"
#include "render/coverage_tiles.hpp"
#include "render/draw_list.hpp"
#include "render/frame_lights.hpp"
#include "render/frame_validation.hpp"
#include "render/gl_handles.hpp"
#include "render/gl_utils.hpp"
#include "render/ground_pass.hpp"
#include "render/line_pass.hpp"
#include "render/overlay_layout.hpp"
#include "render/osmesa_context.hpp"
#include "render/plot_pass.hpp"
#include "render/resolve_pass.hpp"
#include "render/shadow_pass.hpp"
#include "render/surface_pass.hpp"
#include "render/text_pass.hpp"
#include "render/text_rasterizer.hpp"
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

struct Renderer::Impl {
  // the context is declared first, so it is destroyed after every GL object
  OsMesaContext context;
  int width = 0;
  int height = 0;
  int samples = 1;

  // the passes, each with its programs; the surface programs are compiled on
  // first use for each light count and shadow setting
  SurfacePass surfaces;
  GroundPass ground;
  ShadowPass shadows;
  LinePass lines;
  ContactShadowPass contact_shadows;
  std::optional<ResolvePass> resolver;  // with multisampling only

  // the output: background and ground are drawn here single-sampled, then the
  // multisampled surfaces are resolved over them (with samples == 1 everything
  // is drawn here directly, using its depth buffer)
  GlRenderbuffer output_color;
  GlRenderbuffer output_depth;
  GlFramebuffer output_framebuffer;
  GlTexture multisample_color;
  GlRenderbuffer multisample_depth;
  GlFramebuffer multisample_framebuffer;
  GlVertexArray empty_vertex_array;  // the full-screen passes have no vertex attributes

  // triangles, re-filled every frame into buffers that only grow
  GlVertexArray surface_vertex_array;
  GlBuffer surface_vertices;
  GlBuffer surface_indices;
  std::size_t surface_vertices_capacity = 0;
  std::size_t surface_indices_capacity = 0;

  // CPU staging, kept to avoid reallocating every frame
  DrawList list;
  std::vector<std::uint8_t> readback;
  std::unique_ptr<TextRasterizer> text;  // opened at the first frame with an overlay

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

  void create_framebuffers();
  void create_vertex_arrays();
  void read_image(RgbImage& image);
  void draw_scene(const Frame& frame, RgbImage& image);
  void draw_overlay(const Overlay& overlay, RgbImage& image);
  void draw(const Frame& frame, RgbImage& image);
};

Renderer::Impl::Impl(int width_, int height_, const std::string& shader_dir, int msaa_samples)
    : context(),
      width(width_),
      height(height_),
      samples(std::max(1, msaa_samples)),
      surfaces(shader_dir),
      ground(surfaces.vertex_source(), load_shader_source(shader_dir + "/ground.frag")),
      shadows(shader_dir),
      lines(shader_dir),
      contact_shadows(shader_dir) {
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
  if (samples > 1) resolver.emplace(shader_dir, samples);
  // the surface program for the default lights now, so that a shader that
  // does not compile fails here rather than at the first frame
  surfaces.prepare(2, num_shadow_taps);
  create_framebuffers();
  shadows.create_map();
  contact_shadows.create_maps();
  create_vertex_arrays();
  glEnable(GL_CLIP_DISTANCE0);  // u_clip_plane: what lies below the ground is cut away
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("setting up the renderer");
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
  for (const auto& [attribute, offset] : {std::pair{1, normal_offset}, std::pair{2, color_offset}, std::pair{3, fiber_offset}}) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset * sizeof(float)));
  }

  lines.create_vertex_array();
  if (resolver) resolver->create_vertex_array();
  empty_vertex_array = make_gl_vertex_array();
  glBindVertexArray(0);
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
  draw_scene(frame, image);
  draw_overlay(frame.overlay, image);
}

void Renderer::Impl::draw_overlay(const Overlay& overlay, RgbImage& image) {
  // 7. on the CPU, over the image read back: text, the plot and the colour bar
  if (overlay.empty()) return;
  if (!text) text = std::make_unique<TextRasterizer>();
  const OverlayLayout layout = overlay_layout(width, height);
  Canvas canvas(image);
  draw_text_lines(overlay.lines, layout, *text, canvas);
  if (overlay.plot) draw_plot(*overlay.plot, layout, *text, canvas);
  if (overlay.color_bar) draw_color_bar(*overlay.color_bar, layout, *text, canvas);
}

void Renderer::Impl::draw_scene(const Frame& frame, RgbImage& image) {
  const Eigen::Matrix4d camera_matrix = view_projection(frame.camera, width, height);
  context.make_current();

  // 1. geometry: meshes and arrows (the shadow casters, first), then the ground and the wireframe
  FrameLights lights = gather_lights(frame.lights);
  list.clear();
  for (const SurfaceMesh& mesh : frame.meshes) list.append_mesh(mesh);
  append_arrows(frame, height, list);
  list.end_casters();
  const SceneBounds bounds = caster_bounds(list, frame.camera);
  if (!bounds.has_casters) lights.key_light = -1;
  if (frame.ground) GroundPass::append(frame, bounds, lights, list);
  lines.stage(frame);
  // with the eye above the ground, the ground is drawn first, single-sampled,
  // without depth test, and whatever lies below it is cut away (a clip plane)
  // rather than hidden by it: the multisampled pass then covers only the
  // tiles the geometry does, not the whole ground
  const bool ground_underneath = frame.ground && frame.camera.eye.z() > frame.ground_height;
  const bool ground_in_depth_pass = frame.ground && !ground_underneath;
  const Eigen::Vector4f clip_plane = ground_underneath ? Eigen::Vector4f(0.0f, 0.0f, 1.0f, -frame.ground_height)
                                                       : Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f);

  // 2. upload
  glBindVertexArray(surface_vertex_array.get());
  upload(GL_ARRAY_BUFFER, surface_vertices, surface_vertices_capacity, list.vertex_data);
  upload(GL_ELEMENT_ARRAY_BUFFER, surface_indices, surface_indices_capacity, list.index_data);
  lines.upload();

  // 3. shadow pass
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0 + shadow_map_unit);
  ShadowSetup shadow = shadows.draw(bounds, lights, surface_vertex_array.get(), list.num_caster_indices, clip_plane);
  if (shadow.num_taps > 0) {
    // one tap where the map's texels are smaller than a couple of pixels on screen
    const double focal_pixels = 0.5 * height / std::tan(0.5 * frame.camera.fov_y_deg * 3.14159265358979323846 / 180.0);
    shadow.num_taps = shadow_taps(2.0 * bounds.radius / shadow_map_size, (frame.camera.eye - bounds.centre).norm(),
                                  focal_pixels);
  }
  shadows.bind_map();
  ContactShadowSetup contact;
  if (frame.ground && frame.contact_shadow && bounds.has_casters)
    contact = contact_shadows.draw(list, frame.ground_height, bounds.radius, surface_vertex_array.get(),
                                   empty_vertex_array.get());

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
    ground.draw(frame, camera_matrix, bounds, lights, shadow, contact, list, surface_vertex_array.get());
  }

  // 5. surfaces, arrows and wireframe with depth test: multisampled on the
  // tiles they can cover, then resolved over the output
  std::vector<PixelRect> runs;
  if (samples > 1) {
    CoverageTiles tiles(camera_matrix, width, height);
    tiles.add_triangles(list.vertex_data, list.num_caster_vertices, floats_per_vertex, list.index_data,
                        list.num_caster_indices);
    tiles.add_segments(lines.points());
    if (ground_in_depth_pass) tiles.cover_everything();
    runs = tiles.runs();
    if (runs.empty()) {
      read_image(image);
      return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, multisample_framebuffer.get());
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    for (const PixelRect& run : runs) {
      glScissor(run.x, run.y, run.width, run.height);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    const PixelRect all = CoverageTiles::bounds(runs);
    glScissor(all.x, all.y, all.width, all.height);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // surfaces sit a little behind their exact depth, so wireframe lines on them show
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  surfaces.draw(frame, camera_matrix, lights, shadow, list, surface_vertex_array.get(), clip_plane);
  if (ground_in_depth_pass)
    ground.draw(frame, camera_matrix, bounds, lights, shadow, contact, list, surface_vertex_array.get());
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
  lines.draw(frame, camera_matrix, clip_plane);
  glBindVertexArray(0);
  if (resolver) resolver->draw(runs, width, height, output_framebuffer.get(), multisample_color.get());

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
