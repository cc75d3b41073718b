#pragma once
/// @file frame_writer.hpp
/// Writes movie frames to PNG files on a worker thread, so encoding overlaps
/// the rendering of the next frames.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "render/png_writer.hpp"
#include "render/rgb_image.hpp"

namespace myofem::render {

/// A bounded queue of (image, path) jobs and one worker thread that writes
/// them in order with write_png (each file appears whole or not at all).
/// After the first failure the worker writes nothing more; submit() and
/// finish() then rethrow that failure. Not copyable or movable; use from one
/// thread (the worker is internal).
class FrameWriter {
 public:
  /// Starts the worker thread.
  /// @param[in] max_queued jobs that may wait (besides the one being written) before submit() blocks, >= 1
  /// @param[in] options PNG encoding of every frame
  explicit FrameWriter(std::size_t max_queued = 4, PngOptions options = {});
  /// Stops the worker: frames still queued are dropped (each file is then
  /// absent, never partial) and errors are discarded. Call finish() to keep them.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues `image` for writing to `path`, waiting while the queue is full.
  /// Rethrows the first failure of an earlier frame; throws std::logic_error
  /// after finish().
  /// @param[in] image taken by value (move it in to avoid a copy)
  /// @param[in] path the PNG file to write
  void submit(RgbImage image, std::string path);

  /// Waits until every queued frame is written, joins the worker, and
  /// rethrows the first failure, if any. Later calls rethrow it again.
  void finish();

  /// Frames written so far.
  std::size_t num_written() const;

 private:
  struct Job {
    RgbImage image;
    std::string path;
  };

  void work();

  const std::size_t m_max_queued;
  const PngOptions m_options;
  mutable std::mutex m_mutex;
  std::condition_variable m_job_ready;  ///< a job was queued, or the writer stops
  std::condition_variable m_slot_free;  ///< a job left the queue, or the worker failed
  std::deque<Job> m_queue;
  std::exception_ptr m_error;
  std::size_t m_num_written = 0;
  bool m_stopping = false;  ///< finish() or the destructor: the worker ends once the queue is empty
  bool m_dropping = false;  ///< the destructor: the worker ends now
  bool m_finished = false;
  std::thread m_worker;  ///< declared last: starts after every other member exists
};

}  // namespace myofem::render
