#pragma once
// Wall time per named phase of the step, for the log's performance summary. A step has nine
// phases; reading the system clock nine times costs about 0.2 us, a tenth of a 64-particle step,
// so phases are counted in CPU time-stamp ticks (a few ns to read) and converted to seconds with
// the steady clock over the whole run.
#include <array>
#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace pdamp {

enum class Phase {
  Integrate,
  Cavities,
  Neighbours,
  ClearForces,
  Contacts,
  Structure,
  Velocities,
  Checks,
  Outputs,
  Count
};

inline const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Integrate:
      return "integrate positions";
    case Phase::Cavities:
      return "move cavities";
    case Phase::Neighbours:
      return "neighbour lists";
    case Phase::ClearForces:
      return "clear forces + body loads";
    case Phase::Contacts:
      return "contact forces";
    case Phase::Structure:
      return "structure and loads";
    case Phase::Velocities:
      return "integrate velocities";
    case Phase::Checks:
      return "failure checks";
    case Phase::Outputs:
      return "outputs";
    case Phase::Count:
      break;
  }
  return "?";
}

class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;

  static std::uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
#endif
  }

  /// Starts (or resumes) timing: later marks charge the time since the previous mark.
  void start() {
    last_ = ticks();
    if (!running_) {
      running_ = true;
      wall_started_ = Clock::now();
      ticks_started_ = last_;
    }
  }
  /// Charges the ticks since the last mark to `phase`.
  void mark(Phase phase) {
    const std::uint64_t now = ticks();
    ticks_[static_cast<size_t>(phase)] += now - last_;
    last_ = now;
  }
  void reset() {
    ticks_.fill(0);
    running_ = false;
  }
  /// Seconds spent in `phase` so far.
  double seconds(Phase phase) const {
    return static_cast<double>(ticks_[static_cast<size_t>(phase)]) * seconds_per_tick();
  }
  double total() const {
    double t = 0.0;
    for (int k = 0; k < static_cast<int>(Phase::Count); ++k) t += seconds(static_cast<Phase>(k));
    return t;
  }

 private:
  double seconds_per_tick() const {
    if (!running_) return 0.0;
    const double wall = std::chrono::duration<double>(Clock::now() - wall_started_).count();
    const std::uint64_t elapsed = ticks() - ticks_started_;
    return elapsed > 0 ? wall / static_cast<double>(elapsed) : 0.0;
  }

  std::array<std::uint64_t, static_cast<size_t>(Phase::Count)> ticks_{};
  std::uint64_t last_ = 0, ticks_started_ = 0;
  Clock::time_point wall_started_;
  bool running_ = false;
};

}  // namespace pdamp
