#pragma once
#include "app/command_line.h"

namespace pdamp {

/// `pdamp ringdown OUTDIR [--node N] [--dof D] [--signal u|v|a] [--g VALUE] [--t0 T] [--trim P]
/// [--window P] [--plot yes|no]`: the damping ratio and frequency of the free decay of node N along D
/// in OUTDIR/history.csv by the Hilbert envelope (post/ringdown.h), and the damping against
/// amplitude in sliding windows. Defaults: the first history node, the DOF its displacement varies
/// most along, the displacement. Writes OUTDIR/ringdown.csv, damping_vs_amplitude.csv and their
/// PNG plots; prints `key: value` lines, zeta and frequency among them. Bad arguments and missing
/// files throw InputError.
int ringdown_command(const CommandLine& cl);

}  // namespace pdamp
