#pragma once
// Restart files (deck.md section 4, docs/outputs.md "Restart"): OUTDIR/restart_NNNNNN.h5 with the
// solver's complete state (solver/solver_state.h), every output's count and last time, and a
// fingerprint of the model, so that `pdamp run DECK --restart FILE` continues the run exactly.
#include <memory>
#include <string>
#include <vector>

#include "io/model_fingerprint.h"
#include "io/output_writer.h"
#include "solver/solver_state.h"

namespace pdamp {

class Model;

/// What a restart file holds.
struct RestartData {
  ModelFingerprint fingerprint;  ///< facts empty in files of earlier versions
  SolverState solver;
  std::vector<ScheduleEntryState> schedule;
};

/// Writes `path` (through `path`.tmp, renamed when complete). Throws RunError on failure.
void write_restart(const std::string& path, const RestartData& data);
/// Reads a restart file. Throws InputError when it cannot be read or is not a pdamp restart file.
RestartData read_restart(const std::string& path);

/// OUTDIR/restart_NNNNNN.h5, NNNNNN counting from `first_index` (0, or the count a restart resumes
/// at). The writer records `schedule` (which owns it) as it stands after the step's other outputs.
std::unique_ptr<OutputWriter> make_restart_writer(const Model& model, const std::string& out_dir,
                                                  const OutputSchedule& schedule, ModelFingerprint fingerprint,
                                                  long long first_index = 0);

/// OUTDIR/restart_NNNNNN.h5 for index `index`.
std::string restart_path(const std::string& out_dir, long long index);

}  // namespace pdamp
