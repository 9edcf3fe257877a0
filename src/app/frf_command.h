#pragma once
#include "app/command_line.h"

namespace pdamp {

/// `pdamp frf OUTDIR [OUTDIR2] [--node N] [--dof D] [--measured FILE.csv] [--plot yes|no]`: the
/// steady-state response at each dwell of the stepped sweep in OUTDIR/sweep.csv, from the
/// displacement of node N along D in OUTDIR/history.csv (default: the swept node and DOF). Writes
/// OUTDIR/frf.csv and OUTDIR/frf.png (OUTDIR2's sweep, e.g. the same sweep played downwards, is
/// analysed alike, written to OUTDIR2/frf.csv and overlaid on the plot; so is a measured FRF, a CSV
/// with columns freq and amplitude). Prints `key: value` lines, peak_frequency and peak_amplitude
/// among them. Bad arguments and missing files throw InputError.
int frf_command(const CommandLine& cl);

}  // namespace pdamp
