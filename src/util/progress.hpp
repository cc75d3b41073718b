#pragma once
/// @file progress.hpp
/// Progress of a long command on stderr: on a terminal a bar that redraws in
/// place (the work done over the total, the steps taken, an ETA), in a log a
/// plain line at a steady interval of wall time instead. A command opens one
/// Task; the solvers report to it from deep inside through free functions
/// that cost one relaxed atomic load when no task is open:
///
///     progress::Task task("simulate", duration, "s", std::cerr);  // the command
///     progress::report(t);  progress::set_steps(stats.steps);      // the integrator
///
/// The environment may choose: MYOFEM_PROGRESS = terminal | log | off (default:
/// terminal when stderr is one, else log), MYOFEM_PROGRESS_INTERVAL = seconds
/// between log lines (default 10).

#include <atomic>
#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace myofem::progress {

class Task;

namespace detail {
extern std::atomic<Task*> g_task;
}

/// Whether a task is open (in this process).
inline bool active() { return detail::g_task.load(std::memory_order_relaxed) != nullptr; }
/// The work done so far, in the open task's units (no-op without one).
void report(double done);
/// The steps taken so far (an integrator's count).
void set_steps(long steps);
/// Steps taken since the last report (Newton iterations).
void add_steps(long steps);

/// One long piece of work. While it lives, report() and the step counts go
/// to it; a Task opened while another is open stays silent. Not copyable.
class Task {
 public:
  /// @param[in] name what is done ("simulate")
  /// @param[in] total the work's size in `unit` (s of simulated time, lengths), > 0
  /// @param[in] log where to write (not owned; must outlive the task)
  Task(std::string name, double total, std::string unit, std::ostream& log);
  /// Ends the bar's line on a terminal.
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  void report(double done);
  void set_steps(long steps);
  void add_steps(long steps);

 private:
  enum class Mode { off, terminal, log };
  void draw(bool last);

  std::string m_name;
  double m_total;
  std::string m_unit;
  std::ostream& m_log;
  Mode m_mode;
  double m_interval;  ///< s between log lines
  bool m_open = false;  ///< this task is the one reports go to
  std::mutex m_mutex;
  double m_done = 0.0;
  long m_steps = 0;
  bool m_drawn = false;
  std::chrono::steady_clock::time_point m_start;
  std::chrono::steady_clock::time_point m_last_draw;
};

}  // namespace myofem::progress
