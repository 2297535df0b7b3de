#include "interrupt.hpp"

#include <atomic>

namespace tie::cli {
namespace {

// Written by the handler, on whichever thread the signal lands (a oneTBB worker too), read by
// the planner's: a lock-free atomic is safe in a handler and between threads.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onSignal(int signal) {
  g_signal.store(signal, std::memory_order_relaxed);
}

}  // namespace

Interrupt::Interrupt() {
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the second Ctrl-C kills as it always does (a run that does not stop soon
  // enough); SA_RESTART: reads and writes in progress are not cut short by the first.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

Interrupt::~Interrupt() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int Interrupt::caught() const {
  return g_signal.load(std::memory_order_relaxed);
}

}  // namespace tie::cli
