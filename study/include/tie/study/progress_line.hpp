#pragma once
// The study's progress line on stderr, the same for both executors:
//   study: 7/20 trials done (2 from before), 2 running, 11 queued, 0 failed, 0m41s elapsed, ETA
//   1m52s
// rewritten in place every second on a terminal, a new line every 30 s otherwise (and at every
// finished trial when forced).
#include <chrono>
#include <string>

namespace tie::study {

struct Progress {
  int done = 0;  // finished trials, including those from before
  int running = 0, queued = 0, failed = 0;
  double eta_seconds = 0.0;
};

class ProgressLine {
 public:
  ProgressLine(int total, int skipped);
  void show(const Progress& p, bool force);
  // A message on its own line (a failed trial), not overwritten by the next progress line.
  void message(const std::string& text);
  // Ends the line on a terminal.
  void finish();
  double elapsedSeconds() const;

 private:
  using Wall = std::chrono::steady_clock;
  int total_, skipped_;
  bool tty_;
  bool open_ = false;  // a line without its newline is on the terminal
  Wall::time_point start_, last_;
};

// "1m05s", "2h07m".
std::string durationText(double seconds);

}  // namespace tie::study
