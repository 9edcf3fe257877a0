#pragma once
// *DATABASE_VTK: frames for ParaView and `pdamp render` (deck.md section 4, docs/outputs.md).
#include <memory>
#include <string>

#include "io/output_writer.h"

namespace pdamp {

class Model;

/// Writes, at every output, `OUT_DIR/frames/particles_NNNNNN.vtp` (one point per particle centre,
/// in ascending node id; point data `id`, `radius`, `velocity`, `angular_velocity`, `force`),
/// `OUT_DIR/frames/cavity_NNNNNN.vtp` (every cavity's surface where it is at that time) and
/// rewrites `OUT_DIR/frames.pvd`, the time series index. NNNNNN counts the outputs from 0. Each file
/// is written under a temporary name in its folder and then renamed, so a file that exists is whole.
/// Frame files of an earlier run in `OUT_DIR/frames` are removed when the writer is made; on a
/// restart (`resume_count` >= 0) the stopped run's first `resume_count` frames and their frames.pvd
/// entries stay. Throws RunError when the folder or a file cannot be written.
std::unique_ptr<OutputWriter> make_vtk_writer(const Model& model, const std::string& out_dir,
                                              long long resume_count = -1);

}  // namespace pdamp
