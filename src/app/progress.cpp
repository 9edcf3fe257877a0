#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace pdamp {

Progress::Progress(double end_time, long long end_cycle, std::function<void(const std::string&)> log_line,
                   bool terminal)
    : end_time_(end_time),
      end_cycle_(end_cycle),
      log_line_(std::move(log_line)),
      terminal_(terminal && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::fraction(double time, long long steps) const {
  double f = end_time_ > 0 ? time / end_time_ : 0.0;
  if (end_cycle_ > 0) f = std::max(f, static_cast<double>(steps) / static_cast<double>(end_cycle_));
  return std::clamp(f, 0.0, 1.0);
}

void Progress::report(double time, long long steps) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double f = fraction(time, steps);
  const double rate = elapsed > 0 ? static_cast<double>(steps) / elapsed : 0.0;
  const double eta = f > 0 ? elapsed * (1.0 - f) / f : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "%5.1f %%  t = %-11.5g  %.3g steps/s  ETA %.0f s", 100.0 * f, time, rate, eta);
  if (terminal_ && std::chrono::duration<double>(now - last_print_).count() > 0.25) {
    std::fprintf(stderr, "\r%s   ", text);
    std::fflush(stderr);
    last_print_ = now;
    printed_ = true;
  }
  while (next_decile_ <= 9 && f >= next_decile_ / 10.0) {
    log_line_(std::string("Progress: ") + text);
    ++next_decile_;
  }
}

void Progress::finish() {
  if (printed_) std::fprintf(stderr, "\n");
}

}  // namespace pdamp
