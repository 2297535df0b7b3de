#include "tie/study/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace tie::study {

std::string durationText(double s) {
  const long v = s > 0 && s < 1e9 ? long(s + 0.5) : 0;
  char buf[32];
  if (v >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", v / 3600, v / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", v / 60, v % 60);
  return buf;
}

ProgressLine::ProgressLine(int total, int skipped)
    : total_(total),
      skipped_(skipped),
      tty_(::isatty(STDERR_FILENO)),
      start_(Wall::now()),
      last_(Wall::now() - std::chrono::hours(1)) {}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(Wall::now() - start_).count();
}

void ProgressLine::show(const Progress& p, bool force) {
  const auto now = Wall::now();
  if (!force && now - last_ < std::chrono::seconds(tty_ ? 1 : 30)) return;
  last_ = now;
  std::fprintf(stderr,
               "%sstudy: %d/%d trials done (%d from before), %d running, %d queued, %d failed, "
               "%s elapsed, ETA %s%s",
               tty_ ? "\r\033[K" : "", p.done, total_, skipped_, p.running, p.queued, p.failed,
               durationText(elapsedSeconds()).c_str(), durationText(p.eta_seconds).c_str(),
               tty_ ? "" : "\n");
  open_ = tty_;
  std::fflush(stderr);
}

void ProgressLine::message(const std::string& text) {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
  std::fflush(stderr);
}

}  // namespace tie::study
