#pragma once
// The run's progress: a line that rewrites itself on a terminal (percent, simulated time, steps per
// second, ETA) and one line in the log every 10 %.
#include <chrono>
#include <functional>
#include <string>

namespace pdamp {

class Progress {
 public:
  /// `log_line` receives the 10 % lines; `end_time` and `end_cycle` (0: none) bound the run;
  /// `terminal`: the self-rewriting line on stderr when stderr is a terminal.
  Progress(double end_time, long long end_cycle, std::function<void(const std::string&)> log_line,
           bool terminal = true);
  /// Called after each step; cheap except every few thousand steps.
  void update(double time, long long steps) {
    if (steps % kStride == 0) report(time, steps);
  }
  /// Ends the terminal line.
  void finish();

 private:
  static constexpr long long kStride = 2048;
  void report(double time, long long steps);
  double fraction(double time, long long steps) const;

  double end_time_;
  long long end_cycle_;
  std::function<void(const std::string&)> log_line_;
  bool terminal_;
  int next_decile_ = 1;
  std::chrono::steady_clock::time_point start_, last_print_;
  bool printed_ = false;
};

}  // namespace pdamp
