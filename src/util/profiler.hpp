#pragma once
/// @file profiler.hpp
/// Where the time went: named sections that count calls and sum seconds
/// (std::chrono::steady_clock), for `--profile`. Off by default; then a
/// ScopedTimer costs one relaxed atomic load and records nothing.
///
///     MYOFEM_PROFILE_SCOPE("solve.factorization");   // times the enclosing block
///     profile::add_count("cvode.steps", stats.steps); // a count without time
///
/// Sections with the same name are one accumulator. Sections nest (a
/// factorisation inside a Jacobian setup), so their seconds do not add up to
/// the total. Thread-safe (the PNG writer times itself on its own thread).

#include <atomic>
#include <chrono>
#include <ostream>
#include <string>
#include <vector>

namespace myofem::profile {

namespace detail {
extern std::atomic<bool> g_enabled;
}

/// Whether sections record (the commands turn it on for --profile).
void set_enabled(bool enabled);
inline bool enabled() { return detail::g_enabled.load(std::memory_order_relaxed); }

/// One named accumulator. Give it static storage duration at its call site
/// (MYOFEM_PROFILE_SCOPE does); it registers itself for report().
class Section {
 public:
  /// @param[in] name a string literal (kept by pointer)
  explicit Section(const char* name);
  Section(const Section&) = delete;
  Section& operator=(const Section&) = delete;

  void add(std::chrono::steady_clock::duration elapsed, long calls = 1) {
    m_calls.fetch_add(calls, std::memory_order_relaxed);
    m_nanoseconds.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count(),
                            std::memory_order_relaxed);
    m_timed.store(true, std::memory_order_relaxed);
  }
  void count(long calls) { m_calls.fetch_add(calls, std::memory_order_relaxed); }

  const char* name() const { return m_name; }
  long calls() const { return m_calls.load(std::memory_order_relaxed); }
  double seconds() const { return 1e-9 * static_cast<double>(m_nanoseconds.load(std::memory_order_relaxed)); }
  bool timed() const { return m_timed.load(std::memory_order_relaxed); }
  void reset();

 private:
  const char* m_name;
  std::atomic<long> m_calls{0};
  std::atomic<long long> m_nanoseconds{0};
  std::atomic<bool> m_timed{false};
};

/// Adds the time from construction to destruction (and one call) to a
/// section, when profiling is on.
class ScopedTimer {
 public:
  explicit ScopedTimer(Section& section) : m_section(enabled() ? &section : nullptr) {
    if (m_section) m_start = std::chrono::steady_clock::now();
  }
  ~ScopedTimer() {
    if (m_section) m_section->add(std::chrono::steady_clock::now() - m_start);
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Section* m_section;
  std::chrono::steady_clock::time_point m_start{};
};

/// Adds `calls` to the section named `name` (created on first use), when
/// profiling is on. For counts known only at the end (CVODE's steps).
void add_count(const char* name, long calls);

/// One line per section that recorded anything, sorted by name:
///     profile: <name> <count> <seconds>     (seconds "-" for pure counts)
/// after a header line "profile: section count seconds" and a line
/// "profile: process.cpu 1 <CPU seconds of the process, all threads>".
void report(std::ostream& out);

/// The recorded sections as (name, calls, seconds; seconds < 0 for pure counts), merged by name, sorted.
struct Entry {
  std::string name;
  long calls;
  double seconds;
};
std::vector<Entry> entries();

/// Zeroes every section (tests).
void reset();

}  // namespace myofem::profile

#define MYOFEM_PROFILE_CONCAT_(a, b) a##b
#define MYOFEM_PROFILE_CONCAT(a, b) MYOFEM_PROFILE_CONCAT_(a, b)
/// Times the rest of the enclosing block into the section `name` (a literal).
#define MYOFEM_PROFILE_SCOPE(name)                                                                        \
  static ::myofem::profile::Section MYOFEM_PROFILE_CONCAT(myofem_profile_section_, __LINE__){name};      \
  const ::myofem::profile::ScopedTimer MYOFEM_PROFILE_CONCAT(myofem_profile_timer_, __LINE__){           \
      MYOFEM_PROFILE_CONCAT(myofem_profile_section_, __LINE__)}
