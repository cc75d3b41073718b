#include "app/render_command.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <limits>
#include <memory>
#include <optional>
#include <regex>

#include "app/cache_match.hpp"
#include "app/frame_assembly.hpp"
#include "app/huge_page_relaunch.hpp"
#include "app/movie_look.hpp"
#include "app/simulation_thread.hpp"
#include "io/integrator_stats_line.hpp"
#include "io/trajectory_cache.hpp"
#include "model/frame_clip.hpp"
#include "model/trajectory_sample.hpp"
#include "render/contact_sheet.hpp"
#include "render/frame_writer.hpp"
#include "render/png_writer.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "solve/trajectory.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"
#include "util/progress.hpp"
#include "util/shell_quote.hpp"

namespace myofem::app {

namespace {

namespace fs = std::filesystem;

struct FrameRange {
  long first;
  long end;  // exclusive
};

FrameRange parse_range(const std::string& text, long num_frames, const std::string& scene_path) {
  if (text.empty()) return {0, num_frames};
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]+):([0-9]+)")))
    throw InputError("--frames", 0, "expected A:B (first frame, one past the last), got '" + text + "'");
  // a number too long for a long is past the end of any clip
  const auto frame_number = [](const std::string& digits) {
    long value = std::numeric_limits<long>::max();
    std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return value;
  };
  const long first = frame_number(m[1]), end = frame_number(m[2]);
  if (first >= end && end <= num_frames) throw InputError("--frames", 0, "the range " + text + " is empty");
  if (end > num_frames)
    throw InputError(scene_path, 0,
                     "--frames " + text + ": the clip has " + std::to_string(num_frames) +
                         (num_frames == 1 ? " frame" : " frames"));
  return {first, end};
}

void parse_size(const std::string& text, scene::RenderSpec& spec) {
  if (text.empty()) return;
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]+)x([0-9]+)")))
    throw InputError("--size", 0, "expected WxH, got '" + text + "'");
  // too many digits for an int is too large
  const auto side = [](const std::string& digits) {
    int value = std::numeric_limits<int>::max();
    std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return value;
  };
  const int width = side(m[1]), height = side(m[2]);
  if (width < 2 || height < 2 || width > 8192 || height > 8192)
    throw InputError("--size", 0, "width and height must lie in 2..8192");
  spec.width = width;
  spec.height = height;
}

std::string frame_name(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04ld.png", index);
  return name;
}

bool have_program(const char* name) {
  return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0;
}

void encode_movie(const RenderRequest& request, const scene::RenderSpec& spec, const FrameRange& range,
                  std::ostream& log) {
  if (!have_program("ffmpeg")) {
    log << "warning: ffmpeg is not installed, so no movie was made (the frames are in " << request.output_dir
        << "); install it with: apt-get install ffmpeg\n";
    return;
  }
  // H.264 needs even sizes: pad by one pixel where odd; write, then rename
  const fs::path temporary = temporary_for(request.movie, ".mp4");
  char fps[32];
  std::snprintf(fps, sizeof fps, "%.9g", spec.fps);
  // ffmpeg reads % in the input as its pattern: a literal one is %%
  std::string frames_dir = request.output_dir;
  for (std::size_t at = frames_dir.find('%'); at != std::string::npos; at = frames_dir.find('%', at + 2))
    frames_dir.insert(at, 1, '%');
  const std::string command = "ffmpeg -y -loglevel error -framerate " + std::string(fps) + " -start_number " +
                              std::to_string(range.first) + " -i " +
                              shell_quote((fs::path(frames_dir) / "frame_%04d.png").string()) + " -frames:v " +
                              std::to_string(range.end - range.first) +
                              " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p " +
                              shell_quote(temporary.string());
  if (std::system(command.c_str()) != 0) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError(request.movie, 0, "ffmpeg failed to encode the movie");
  }
  install_file(temporary.string(), request.movie);
  log << "wrote " << request.movie << "\n";
}

struct DrawingSetup {
  render::Renderer renderer;
  std::unique_ptr<const FrameAssembly> assembly;
};

/// The GL context and shaders on this thread (they belong to it), the
/// surfaces' loading and embedding meanwhile on a thread of its own.
DrawingSetup start_drawing(const scene::Scene& scene) {
  auto embedding = std::async(std::launch::async, [&scene] { return std::make_unique<const FrameAssembly>(scene); });
  std::optional<render::Renderer> renderer;
  std::exception_ptr gl_failure;
  try {
    MYOFEM_PROFILE_SCOPE("render.gl_context");
    const auto& spec = scene.render;
    renderer.emplace(spec.width, spec.height, std::string(MYOFEM_SOURCE_DIR) + "/shaders", spec.msaa);
  } catch (...) {
    gl_failure = std::current_exception();
  }
  std::unique_ptr<const FrameAssembly> assembly = [&] {
    MYOFEM_PROFILE_SCOPE("render.embedding_wait");  // the GL context was ready first
    return embedding.get();  // a bad surface is reported before a GL failure, as when they ran in turn
  }();
  if (gl_failure) std::rethrow_exception(gl_failure);
  return {std::move(*renderer), std::move(assembly)};
}

class Progress {
 public:
  Progress(long total, std::ostream& log) : m_total(total), m_log(log), m_terminal(::isatty(STDERR_FILENO) != 0) {}
  void frame_done(long done, long index, double time) {
    if (m_terminal) {
      const int width = 40, filled = static_cast<int>(width * done / m_total);
      m_log << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << m_total
            << (done == m_total ? "\n" : "") << std::flush;
    } else {
      char line[96];
      std::snprintf(line, sizeof line, "frame %ld (%ld/%ld) t = %.4f s\n", index, done, m_total, time);
      m_log << line;
    }
  }

 private:
  long m_total;
  std::ostream& m_log;
  bool m_terminal;
};

/// Every sample of the clip from the simulation, in order; a failure is kept
/// (the samples before it are the clip so far).
std::vector<model::TrajectorySample> whole_clip(SimulationThread& simulation, double duration, std::ostream& log,
                                                std::exception_ptr& failure) {
  MYOFEM_PROFILE_SCOPE("render.sim_wait");
  const progress::Task task("simulate (the whole clip, before drawing)", duration, "s", log);
  std::vector<model::TrajectorySample> samples;
  try {
    while (std::optional<SimulationThread::Frame> next = simulation.next()) samples.push_back(std::move(next->sample));
  } catch (const SolverError&) {
    failure = std::current_exception();
  }
  return samples;
}

std::string sheet_label(long frame, double time) {
  char label[64];
  std::snprintf(label, sizeof label, "frame %ld   t = %.3f s", frame, time);
  return label;
}

}  // namespace

void run_render(const RenderRequest& request, std::ostream& log) {
  scene::Scene scene = scene::load_scene(request.scene_path);
  if (!request.color_by.empty()) {
    const auto fields = choices_of(scene::ColorBy{});
    const std::optional<scene::ColorBy> field = fields.parse(request.color_by);
    if (!field)
      throw InputError("--color-by", 0, "unknown field '" + request.color_by + "' (known: " + fields.listing() + ")");
    scene.render.field.field = *field;
  }
  parse_size(request.size, scene.render);
  const auto& spec = scene.render;
  const model::FrameClip clip = model::frame_clip(scene);
  const FrameRange range = parse_range(request.frames, clip.size(), request.scene_path);
  if (request.every < 1) throw InputError("--every", 0, "must be at least 1");
  if (request.output_dir.empty() && request.contact_sheet.empty())
    throw InputError("render", 0, "give -o DIR for the frames, --contact-sheet F.png, or both");
  if (request.output_dir.empty() && !request.movie.empty())
    throw InputError("--movie", 0, "the movie is made from the frames: give -o DIR too");
  // a cache is checked against the scene before anything is written
  std::optional<io::TrajectoryCache> cache;
  if (!request.from_cache.empty()) cache = load_matching_cache(request.from_cache, scene);
  if (!cache) relaunch_if_large(scene.mesh.num_dofs());

  if (!request.output_dir.empty()) {
    std::error_code ec;
    fs::create_directories(request.output_dir, ec);
    if (!fs::is_directory(request.output_dir))
      throw InputError(request.output_dir, 0, "cannot create the output directory");
  }
  if (!request.movie.empty()) check_writable(request.movie);
  if (!request.contact_sheet.empty()) check_writable(request.contact_sheet);

  // the simulation starts first: the model's build and the first steps overlap the renderer's start-up;
  // when a frame's look depends on the whole clip, the whole clip is simulated before the first is drawn
  const bool whole = needs_whole_clip(scene);
  std::optional<SimulationThread> simulation;
  if (!cache) simulation.emplace(scene, clip, whole ? 0 : range.first, whole ? clip.size() : range.end);
  DrawingSetup setup = [&] {
    MYOFEM_PROFILE_SCOPE("render.startup");
    return start_drawing(scene);
  }();
  const FrameAssembly& assembly = *setup.assembly;
  render::Renderer& renderer = setup.renderer;

  std::exception_ptr failure;
  std::vector<model::TrajectorySample> simulated;
  if (simulation && whole) simulated = whole_clip(*simulation, clip.times.back(), log, failure);
  const std::vector<model::TrajectorySample>& samples = cache ? cache->frames : simulated;
  const MovieLook look(scene, assembly, samples);

  render::FrameWriter writer;
  std::optional<render::ContactSheet> sheet;
  std::optional<render::TextRasterizer> sheet_text;
  if (!request.contact_sheet.empty()) {
    sheet.emplace(static_cast<int>((range.end - range.first + request.every - 1) / request.every), spec.width, spec.height);
    sheet_text.emplace();
  }
  const bool write_frames = !request.output_dir.empty();
  const long num_drawn = write_frames ? range.end - range.first : (range.end - range.first + request.every - 1) / request.every;
  Progress progress(num_drawn, log);
  long drawn = 0;
  auto draw = [&](long frame, const model::TrajectorySample& sample) {
    const bool on_sheet = sheet && (frame - range.first) % request.every == 0;
    if (!write_frames && !on_sheet) return;
    const render::Frame shown = assembly.frame(sample, look.at(frame, sample));
    render::RgbImage image = [&] {
      MYOFEM_PROFILE_SCOPE("render.draw");
      return renderer.render(shown);
    }();
    if (on_sheet)
      sheet->add(static_cast<int>((frame - range.first) / request.every), image, sheet_label(frame, sample.time), *sheet_text);
    if (write_frames) {
      MYOFEM_PROFILE_SCOPE("render.png_wait");  // blocked on a full queue
      writer.submit(std::move(image), (fs::path(request.output_dir) / frame_name(frame)).string());
    }
    progress.frame_done(++drawn, frame, sample.time);
  };

  if (cache || whole) {
    for (long frame = range.first; frame < range.end && frame < static_cast<long>(samples.size()); ++frame)
      draw(frame, samples[static_cast<std::size_t>(frame)]);
  } else {
    try {
      while (std::optional<SimulationThread::Frame> next = simulation->next()) draw(next->index, next->sample);
    } catch (const SolverError&) {
      failure = std::current_exception();
    }
  }
  if (failure) {
    writer.finish();  // the frames before the failure stay, whole
    std::rethrow_exception(failure);
  }
  if (simulation && request.print_stats) io::write_integrator_stats(simulation->stats(), log);
  {
    MYOFEM_PROFILE_SCOPE("render.png_wait");
    writer.finish();
  }
  if (write_frames) log << "wrote " << (range.end - range.first) << " frames to " << request.output_dir << "\n";
  if (sheet) {
    render::write_png(sheet->image(), request.contact_sheet);
    log << "wrote " << request.contact_sheet << " (" << sheet->layout().columns << " x " << sheet->layout().rows
        << " frames, every " << request.every << ")\n";
  }
  if (!request.movie.empty()) encode_movie(request, spec, range, log);
}

}  // namespace myofem::app
