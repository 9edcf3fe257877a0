#pragma once
// SIGINT and SIGTERM as LS-DYNA's sense switch: the run finishes its step, writes a restart file
// and its outputs, then stops. One handler per process, shared by every run in it (pdamp batch).
#include <csignal>

namespace pdamp {

/// Installs the stop handlers for its lifetime and puts the previous ones back.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

/// The signal that asked the runs to stop (SIGINT or SIGTERM), or 0.
int stop_requested();

}  // namespace pdamp
