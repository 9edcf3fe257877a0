#pragma once
// *DATABASE_HDF5: results.h5, the histories, energies and frames in one HDF5 file, with the deck
// echoed (deck.md section 4; the layout is in docs/outputs.md, section 4). No HDF5 header here.
#include <memory>
#include <string>

#include "io/output_writer.h"

namespace pdamp {

class Model;

/// Creates `OUT_DIR/results.h5` with the root attributes (title, units, pdamp_version, deck text)
/// and then, for every output, one row of `/history` and `/energy` (the columns of history.csv and
/// energy.csv, one dataset each) and the frame `/frames/NNNNNN`. The outputs are held and written in
/// updates (at most one a second, see hdf5_writer.cpp), each to a copy renamed over results.h5, so
/// a reader always opens a whole file; flush() and close() always update. The root attribute
/// `run_status` is "running" while the run goes and "finished", "failed" or "interrupted" once it
/// has ended (close). `resume_count` >= 0 (a restart): the stopped run's file is cut back to its
/// first `resume_count` outputs, then appended to. Throws RunError when the file cannot be written.
std::unique_ptr<OutputWriter> make_hdf5_writer(const Model& model, const std::string& out_dir,
                                               const std::string& pdamp_version, long long resume_count = -1);

}  // namespace pdamp
