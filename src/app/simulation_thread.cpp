#include "app/simulation_thread.hpp"

#include <stdexcept>
#include <utility>

#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "util/profiler.hpp"

namespace myofem::app {

SimulationThread::SimulationThread(const scene::Scene& scene, const model::FrameClip& clip, long first, long end,
                                   std::size_t max_queued)
    : m_scene(scene), m_clip(clip), m_first(first), m_end(end), m_max_queued(max_queued) {
  if (max_queued == 0) throw std::invalid_argument("SimulationThread: max_queued must be at least 1");
  if (first < 0 || first >= end || end > clip.size())
    throw std::invalid_argument("SimulationThread: the frames must be a non-empty range of the clip");
  m_worker = std::thread([this] { run(); });
}

SimulationThread::~SimulationThread() {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_cancelled = true;
    m_queue.clear();
  }
  m_slot_free.notify_all();
  if (m_worker.joinable()) m_worker.join();
}

std::optional<SimulationThread::Frame> SimulationThread::next() {
  MYOFEM_PROFILE_SCOPE("render.sim_wait");  // the drawing waits for the simulation
  std::unique_lock<std::mutex> lock(m_mutex);
  m_frame_ready.wait(lock, [this] { return !m_queue.empty() || m_done; });
  if (!m_queue.empty()) {
    Frame frame = std::move(m_queue.front());
    m_queue.pop_front();
    lock.unlock();
    m_slot_free.notify_all();
    return frame;
  }
  if (m_error) {
    // reported once: the destructor must not see it again
    const std::exception_ptr error = std::exchange(m_error, nullptr);
    std::rethrow_exception(error);
  }
  return std::nullopt;
}

solve::IntegratorStats SimulationThread::stats() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_stats;
}

void SimulationThread::push(Frame frame) {
  MYOFEM_PROFILE_SCOPE("solve.output_wait");  // the integration waits for the drawing (a full queue)
  std::unique_lock<std::mutex> lock(m_mutex);
  m_slot_free.wait(lock, [this] { return m_queue.size() < m_max_queued || m_cancelled; });
  if (m_cancelled) throw Cancelled{};
  m_queue.push_back(std::move(frame));
  lock.unlock();
  m_frame_ready.notify_one();
}

void SimulationThread::stop_if_cancelled() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_cancelled) throw Cancelled{};
}

void SimulationThread::run() {
  // nothing leaves this thread: a failure goes to next(), a cancellation ends it quietly
  std::exception_ptr error;
  solve::IntegratorStats stats;
  try {
    const model::Model model = model::build_model(m_scene, m_scene.simulation.duration);
    const model::Dynamics dynamics(model);
    long index = 0;
    stats = dynamics.integrate(
        m_scene.simulation.integrator, m_scene.simulation.duration, m_clip.interval,
        [&](double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
          const long frame = index++;
          if (frame >= m_first && frame < m_end)
            push(Frame{frame, dynamics.sample(time, u, v)});
          else
            stop_if_cancelled();  // also before the range: --frames A:B may start late in the clip
        },
        m_clip.times[m_end - 1]);
  } catch (const Cancelled&) {
  } catch (...) {
    error = std::current_exception();
  }
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_error = error;
    m_stats = stats;
    m_done = true;
  }
  m_frame_ready.notify_all();
}

}  // namespace myofem::app
