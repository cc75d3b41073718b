#pragma once
/// @file step_orders.hpp
/// CVODE's internal steps counted by the order each was taken at. CVODE
/// keeps only the last step's order (CVodeGetLastOrder), so the tally reads
/// the step counter and that order each time it observes: the integrator
/// observes at every right-hand side, and every step attempt begins with one,
/// so the steps since the last observation are exactly one, taken at the last
/// order. Whether BDF climbs past order 3 is what decides a clip's step count
/// at a loose tolerance; --profile shows it (cvode.steps_at_order_K).

#include <array>

namespace myofem::solve {

/// BDF orders 1-5, Adams 1-12; index 0 unused.
using StepOrderCounts = std::array<long, 13>;

class StepOrderTally {
 public:
  /// Counts the steps CVODE took since the last observation at its last
  /// order. No exception (called in CVODE's callbacks); a getter's failure
  /// leaves the tally as it was.
  /// @param cvode_memory the opaque CVodeCreate block
  void observe(void* cvode_memory) noexcept;
  /// CVODE restarts its step counter (CVodeReInit): the steps so far are kept.
  void restarted(void* cvode_memory) noexcept;
  /// A fresh start: every count back to zero.
  void clear() noexcept;
  /// The counts, the steps since the last observation included (nothing is changed).
  StepOrderCounts counts(void* cvode_memory) const noexcept;

 private:
  StepOrderCounts m_counts{};
  long m_steps_seen = 0;  // CVODE's step counter at the last observation
};

}  // namespace myofem::solve
