#include "util/profiler.hpp"

#include <algorithm>
#include <ctime>
#include <deque>
#include <map>
#include <mutex>

#include "util/number_format.hpp"

namespace myofem::profile {

namespace detail {
std::atomic<bool> g_enabled{false};
}

namespace {

// every section ever constructed, and the ones add_count made (owned here)
struct Registry {
  std::recursive_mutex mutex;
  std::vector<Section*> sections;
  std::deque<Section> owned;
  std::map<std::string, Section*> by_name;  // add_count's
};

Registry& registry() {
  static Registry instance;  // never destroyed before the sections that use it
  return instance;
}

}  // namespace

void set_enabled(bool enabled) { detail::g_enabled.store(enabled, std::memory_order_relaxed); }

Section::Section(const char* name) : m_name(name) {
  Registry& r = registry();
  const std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.sections.push_back(this);
}

void Section::reset() {
  m_calls.store(0, std::memory_order_relaxed);
  m_nanoseconds.store(0, std::memory_order_relaxed);
  m_timed.store(false, std::memory_order_relaxed);
}

void add_count(const char* name, long calls) {
  if (!enabled()) return;
  Registry& r = registry();
  const std::lock_guard<std::recursive_mutex> lock(r.mutex);
  auto it = r.by_name.find(name);
  if (it == r.by_name.end()) {
    r.owned.emplace_back(name);  // registers itself (the mutex is recursive)
    it = r.by_name.emplace(name, &r.owned.back()).first;
  }
  it->second->count(calls);
}

std::vector<Entry> entries() {
  Registry& r = registry();
  std::map<std::string, Entry> merged;
  const std::lock_guard<std::recursive_mutex> lock(r.mutex);
  for (const Section* s : r.sections) {
    if (s->calls() == 0 && !s->timed()) continue;
    auto [it, inserted] = merged.emplace(s->name(), Entry{s->name(), 0, -1.0});
    it->second.calls += s->calls();
    if (s->timed()) it->second.seconds = std::max(it->second.seconds, 0.0) + s->seconds();
  }
  std::vector<Entry> out;
  for (auto& [name, entry] : merged) out.push_back(entry);
  return out;
}

void report(std::ostream& out) {
  out << "profile: section count seconds\n";
  // CPU time of the whole process so far (all threads): on a loaded machine
  // the sections' steady-clock seconds include waiting for a core
  // profile: %-28s %10ld %12.6f
  auto line = [&](const std::string& name, long calls, const std::string& seconds) {
    out << "profile: " << align_left(name, 28) << ' ' << align_right(std::to_string(calls), 10) << ' '
        << align_right(seconds, 12) << '\n';
  };
  line("process.cpu", 1, format_fixed(static_cast<double>(std::clock()) / CLOCKS_PER_SEC, 6));
  for (const Entry& e : entries()) line(e.name, e.calls, e.seconds >= 0.0 ? format_fixed(e.seconds, 6) : "-");
}

void reset() {
  Registry& r = registry();
  const std::lock_guard<std::recursive_mutex> lock(r.mutex);
  for (Section* s : r.sections) s->reset();
}

}  // namespace myofem::profile
