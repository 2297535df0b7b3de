#include "tie/planners/plan_clock.hpp"

#include <time.h>

#include <algorithm>

namespace tie {

double processCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

PlanClock::PlanClock(ClockKind kind)
    : kind_(kind), wall_start_(Wall::now()), wall_sync_(wall_start_) {
  if (kind_ == ClockKind::process_cpu) cpu_start_ = cpu_sync_ = processCpuSeconds();
}

double PlanClock::seconds() {
  const Wall::time_point now = Wall::now();
  if (kind_ == ClockKind::wall) return std::chrono::duration<double>(now - wall_start_).count();
  const double since_sync = std::chrono::duration<double>(now - wall_sync_).count();
  double s;
  if (since_sync >= 1e-3) {
    cpu_sync_ = processCpuSeconds();
    wall_sync_ = now;
    s = cpu_sync_ - cpu_start_;
  } else {
    s = cpu_sync_ - cpu_start_ + since_sync;
  }
  last_ = std::max(last_, s);
  return last_;
}

}  // namespace tie
