#pragma once
/// @file simulation_thread.hpp
/// Simulates a scene's clip on a thread of its own and hands the frames'
/// samples, in order, to the thread that draws them, through a bounded queue:
/// `render` then draws while the integration runs, and builds its renderer
/// (GL context, shaders, surface embedding) while the model is built.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "model/frame_clip.hpp"
#include "model/trajectory_sample.hpp"
#include "scene/scene.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::app {

/// One producer thread (build the model, integrate from rest as far as the
/// last wanted frame, on the very steps of a full run) and one consumer,
/// next(). The producer waits while `max_queued` samples wait. Not copyable
/// or movable; call next() from one thread.
class SimulationThread {
 public:
  struct Frame {
    long index;  ///< clip frame
    model::TrajectorySample sample;
  };

  /// Starts the thread. Keeps references to `scene` and `clip` (they must outlive this).
  /// @param[in] first, end the frames wanted, [first, end) with 0 <= first < end <= clip.size()
  /// @param[in] max_queued samples that may wait before the integration waits, >= 1
  SimulationThread(const scene::Scene& scene, const model::FrameClip& clip, long first, long end,
                   std::size_t max_queued = 8);
  /// Stops the integration at its next output, wanted or not (the model's
  /// build at its end), and joins the thread; a failure not yet reported is dropped.
  ~SimulationThread();
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  /// The next wanted frame, waiting for it; nullopt after the last. When the
  /// model's build or the integration failed, the frames before the failure
  /// come first and then this rethrows the failure (SolverError, InputError).
  std::optional<Frame> next();

  /// The integrator's counts; complete once next() returned nullopt.
  solve::IntegratorStats stats() const;

 private:
  struct Cancelled {};  // thrown from the output callback to stop the integration

  void run();
  void push(Frame frame);
  void stop_if_cancelled() const;

  const scene::Scene& m_scene;
  const model::FrameClip& m_clip;
  const long m_first;
  const long m_end;
  const std::size_t m_max_queued;
  mutable std::mutex m_mutex;
  std::condition_variable m_frame_ready;  ///< a frame was queued, or the producer ended
  std::condition_variable m_slot_free;    ///< a frame left the queue, or the consumer stopped
  std::deque<Frame> m_queue;
  std::exception_ptr m_error;
  solve::IntegratorStats m_stats;
  bool m_done = false;       ///< the producer ended (after its last frame or a failure)
  bool m_cancelled = false;  ///< the destructor: the producer stops at its next output
  std::thread m_worker;      ///< declared last: starts after every other member exists
};

}  // namespace myofem::app
