#include "solve/step_orders.hpp"

#include <cvode/cvode.h>

namespace myofem::solve {

namespace {

/// Adds the steps CVODE took after `seen` to `counts` at its last order; returns its step counter.
long add_new_steps(void* memory, long seen, StepOrderCounts& counts) noexcept {
  long steps = 0;
  if (!memory || CVodeGetNumSteps(memory, &steps) != CV_SUCCESS || steps <= seen) return seen;
  int order = 0;
  if (CVodeGetLastOrder(memory, &order) != CV_SUCCESS || order < 1 || order >= static_cast<int>(counts.size()))
    return seen;
  counts[static_cast<std::size_t>(order)] += steps - seen;
  return steps;
}

}  // namespace

void StepOrderTally::observe(void* cvode_memory) noexcept {
  m_steps_seen = add_new_steps(cvode_memory, m_steps_seen, m_counts);
}

void StepOrderTally::restarted(void* cvode_memory) noexcept {
  observe(cvode_memory);
  m_steps_seen = 0;
}

void StepOrderTally::clear() noexcept {
  m_counts.fill(0);
  m_steps_seen = 0;
}

StepOrderCounts StepOrderTally::counts(void* cvode_memory) const noexcept {
  StepOrderCounts counts = m_counts;
  add_new_steps(cvode_memory, m_steps_seen, counts);
  return counts;
}

}  // namespace myofem::solve
