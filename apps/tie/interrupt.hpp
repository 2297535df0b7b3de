#pragma once
// SIGINT and SIGTERM as a request to stop a long run and keep what it found: while an Interrupt
// exists, the first of them only sets a flag (the planner's stop predicate reads it once per
// round); a second one ends the process as usual.
#include <csignal>

namespace tie::cli {

class Interrupt {
 public:
  Interrupt();   // installs the handlers
  ~Interrupt();  // restores the previous ones
  Interrupt(const Interrupt&) = delete;
  Interrupt& operator=(const Interrupt&) = delete;

  // The signal caught (SIGINT or SIGTERM), 0 if none.
  int caught() const;

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

}  // namespace tie::cli
