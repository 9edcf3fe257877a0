#pragma once
// One run of a deck into an output folder: what `pdamp run` does, and what `pdamp batch` does per
// row (several at once, on threads). Everything a run needs comes in the request; nothing global
// but the stop signal (app/stop_signals.h).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "solver/energy_ledger.h"

namespace pdamp {

class MpiSession;

/// A run stopped by SIGINT or SIGTERM after writing a restart file; main() exits with `status`
/// (130 for SIGINT, 143 for SIGTERM).
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(const std::string& message, int exit_status) : std::runtime_error(message), status(exit_status) {}
  int status;
};

struct RunRequest {
  std::string deck;
  std::string out_dir;  ///< empty: the restart file's folder with --restart, else the deck's name beside it
  std::vector<std::pair<std::string, std::string>> overrides;  ///< -D name=value
  std::string restart;                       ///< a restart_NNNNNN.h5 to continue from; empty: from the start
  bool terminal = true;                      ///< the progress line on a terminal (off for batch rows)
  int threads = 1;                           ///< threads asked for (the results are the same bits for any count)
  std::string threads_from = "the default";  ///< where `threads` came from, for the log
  bool thread_every_phase = false;           ///< --thread-every-phase
  bool force = false;  ///< --force: write into a folder holding files pdamp did not write (never over them)
  /// Under mpirun with several ranks: one run over all of them (each holds some cavities); null or
  /// a single rank: the whole run here.
  const MpiSession* ranks = nullptr;
  /// --imbalance: under mpirun, the heaviest rank's work over the mean beyond which the cavities
  /// are split among the ranks again (app/run_ranks.h).
  double imbalance_limit = 1.1;
};

struct RunOutcome {
  std::string out_dir;
  long long steps = 0;
  double end_time = 0.0;  ///< simulated
  double wall_seconds = 0.0;
  long long particles = 0;
  EnergyLedger energy;  ///< at the end
};

/// Reads the deck, runs it and writes the outputs. Bad input throws InputError before anything is
/// written; a failing run writes what it had, then throws RunError; a stop signal ends the step,
/// writes a restart file and the outputs, then throws RunInterrupted. Requires a StopSignals alive
/// in the process for the signals to be seen.
RunOutcome run_job(const RunRequest& request);

/// The default output folder of a deck: its path without the extension.
std::string default_output_dir(const std::string& deck);

}  // namespace pdamp
