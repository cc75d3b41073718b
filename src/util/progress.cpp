#include "util/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace myofem::progress {

namespace detail {
std::atomic<Task*> g_task{nullptr};
}

namespace {

constexpr double terminal_redraw_s = 0.1;
constexpr double default_log_interval_s = 10.0;
constexpr int bar_width = 30;

std::string clock_text(double seconds) {
  char text[32];
  const long whole = std::lround(std::max(0.0, seconds));
  if (whole >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", whole / 3600, whole / 60 % 60, whole % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", whole / 60, whole % 60);
  return text;
}

}  // namespace

void report(double done) {
  if (Task* task = detail::g_task.load(std::memory_order_relaxed)) task->report(done);
}
void set_steps(long steps) {
  if (Task* task = detail::g_task.load(std::memory_order_relaxed)) task->set_steps(steps);
}
void add_steps(long steps) {
  if (Task* task = detail::g_task.load(std::memory_order_relaxed)) task->add_steps(steps);
}

Task::Task(std::string name, double total, std::string unit, std::ostream& log)
    : m_name(std::move(name)),
      m_total(total > 0.0 ? total : 1.0),
      m_unit(std::move(unit)),
      m_log(log),
      m_interval(default_log_interval_s),
      m_start(std::chrono::steady_clock::now()),
      m_last_draw(m_start) {
  const char* mode = std::getenv("MYOFEM_PROGRESS");
  if (mode && std::strcmp(mode, "off") == 0) m_mode = Mode::off;
  else if (mode && std::strcmp(mode, "terminal") == 0) m_mode = Mode::terminal;
  else if (mode && std::strcmp(mode, "log") == 0) m_mode = Mode::log;
  else m_mode = ::isatty(STDERR_FILENO) ? Mode::terminal : Mode::log;
  if (const char* interval = std::getenv("MYOFEM_PROGRESS_INTERVAL")) {
    char* end = nullptr;
    const double seconds = std::strtod(interval, &end);
    if (end != interval && seconds >= 0.0) m_interval = seconds;
  }
  Task* none = nullptr;
  m_open = m_mode != Mode::off && detail::g_task.compare_exchange_strong(none, this);
}

Task::~Task() {
  if (!m_open) return;
  detail::g_task.store(nullptr);
  const std::lock_guard<std::mutex> lock(m_mutex);
  if (m_mode == Mode::terminal && m_drawn) {
    draw(true);
    m_log << '\n' << std::flush;
  }
}

void Task::report(double done) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_done = std::clamp(done, 0.0, m_total);
  draw(false);
}

void Task::set_steps(long steps) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_steps = steps;
}

void Task::add_steps(long steps) {
  const std::lock_guard<std::mutex> lock(m_mutex);
  m_steps += steps;
  draw(false);  // work whose size is not known (continuation) shows its steps
}

void Task::draw(bool last) {
  const auto now = std::chrono::steady_clock::now();
  const double since_draw = std::chrono::duration<double>(now - m_last_draw).count();
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  if (!last && since_draw < (m_mode == Mode::terminal ? terminal_redraw_s : m_interval)) return;
  m_last_draw = now;
  m_drawn = true;
  const double fraction = m_done / m_total;
  const std::string eta = fraction > 0.0 ? clock_text(elapsed * (1.0 - fraction) / fraction) : "?";
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "%.4g/%.4g %s, %ld steps, %s elapsed, ETA %s", m_done, m_total,
                m_unit.c_str(), m_steps, clock_text(elapsed).c_str(), eta.c_str());
  if (m_mode == Mode::terminal) {
    const int filled = static_cast<int>(std::floor(bar_width * fraction));
    m_log << '\r' << m_name << " [" << std::string(filled, '#') << std::string(bar_width - filled, ' ') << "] "
          << numbers << "\x1b[K" << std::flush;
  } else {
    m_log << m_name << ": " << numbers << " (" << std::lround(100.0 * fraction) << "%)\n" << std::flush;
  }
}

}  // namespace myofem::progress
