#include "render/frame_writer.hpp"

#include <stdexcept>

#include "util/profiler.hpp"

namespace myofem::render {

FrameWriter::FrameWriter(std::size_t max_queued, PngOptions options)
    : m_max_queued(max_queued), m_options(options) {
  if (max_queued == 0) throw std::invalid_argument("FrameWriter: max_queued must be at least 1");
  m_worker = std::thread([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_stopping = true;
    m_dropping = true;
    m_queue.clear();
  }
  m_job_ready.notify_all();
  if (m_worker.joinable()) m_worker.join();
}

void FrameWriter::submit(RgbImage image, std::string path) {
  std::unique_lock<std::mutex> lock(m_mutex);
  if (m_finished) throw std::logic_error("FrameWriter: submit after finish");
  m_slot_free.wait(lock, [this] { return m_queue.size() < m_max_queued || m_error; });
  if (m_error) std::rethrow_exception(m_error);
  m_queue.push_back(Job{std::move(image), std::move(path)});
  lock.unlock();
  m_job_ready.notify_one();
}

void FrameWriter::finish() {
  {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_stopping = true;
    m_finished = true;
  }
  m_job_ready.notify_all();
  if (m_worker.joinable()) m_worker.join();
  if (m_error) std::rethrow_exception(m_error);
}

std::size_t FrameWriter::num_written() const {
  const std::lock_guard<std::mutex> lock(m_mutex);
  return m_num_written;
}

void FrameWriter::work() {
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    m_job_ready.wait(lock, [this] { return !m_queue.empty() || m_stopping; });
    if (m_dropping || m_queue.empty()) return;
    Job job = std::move(m_queue.front());
    m_queue.pop_front();
    lock.unlock();
    m_slot_free.notify_all();
    std::exception_ptr failure;
    try {
      MYOFEM_PROFILE_SCOPE("render.png_encode");  // on the writer thread
      write_png(job.image, job.path, m_options);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure) {
      m_error = failure;
      m_queue.clear();
      m_slot_free.notify_all();
      return;
    }
    ++m_num_written;
  }
}

}  // namespace myofem::render
