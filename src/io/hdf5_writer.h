#pragma once
// *DATABASE_HDF5: results.h5, the histories, energies and frames in one HDF5 file, with the deck
// echoed (deck.md section 4; the layout is in docs/outputs.md, section 4). No HDF5 header here.
#include <memory>
#include <string>

#include "io/output_writer.h"

namespace pdamp {

class Model;

/// Creates (truncating) `OUT_DIR/results.h5` with the root attributes (title, units, pdamp_version,
/// deck text) and then, at every output, appends one row to `/history` and `/energy` (the columns of
/// history.csv and energy.csv, one dataset each) and adds the frame `/frames/NNNNNN`; the file is
/// flushed after an output when the last flush is a second (wall time) old or more, and by flush(),
/// so readers see a whole file at most a second behind; it is closed when the writer goes (also when
/// a run fails). The root attribute `run_status` is "running" while the run goes and "finished",
/// "failed" or "interrupted" once it has ended: a file that says "running" after its run is gone
/// was cut off (a killed run) and may be incomplete. `resume_count` >= 0 (a restart): the stopped
/// run's file is reopened and cut back to its first `resume_count` outputs, then appended to.
/// Throws RunError when the file cannot be created or written.
std::unique_ptr<OutputWriter> make_hdf5_writer(const Model& model, const std::string& out_dir,
                                               const std::string& pdamp_version, long long resume_count = -1);

}  // namespace pdamp
