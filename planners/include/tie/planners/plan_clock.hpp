#pragma once
// The clock a planning budget is measured on.
//   wall:        elapsed real time (what a user waits for; thread-scaling studies need it);
//   process_cpu: CPU time consumed by this process. For a single-threaded run it equals wall time
//                on an idle core and does not shrink when the machine is shared, so budgets in a
//                study mean the same amount of work whatever else runs.
// Reading the process CPU clock is a system call (steady_clock is served by the vDSO), so
// process_cpu reads it at most every millisecond of wall time and advances by wall time in between:
// an upper bound of the CPU time between two reads (a run may stop up to a millisecond early, never
// late), kept monotone.
#include <chrono>

namespace tie {

enum class ClockKind { wall, process_cpu };

class PlanClock {
 public:
  explicit PlanClock(ClockKind kind = ClockKind::wall);
  // Seconds since construction on the chosen clock; never decreases.
  double seconds();
  ClockKind kind() const { return kind_; }

 private:
  using Wall = std::chrono::steady_clock;
  ClockKind kind_;
  Wall::time_point wall_start_, wall_sync_;
  double cpu_start_ = 0.0, cpu_sync_ = 0.0, last_ = 0.0;
};

// CPU seconds consumed by this process so far.
double processCpuSeconds();

}  // namespace tie
