#pragma once
#include "app/command_line.h"

namespace pdamp {

/// `pdamp batch DECK --table PARAMS.csv [-o OUTDIR] [-j N]`: one run of DECK per row of PARAMS.csv
/// (its columns are *PARAMETER names, set as by -D), each into OUTDIR/<name or row_NNN>, N rows at
/// once on threads and, under mpirun, the rows shared among the ranks; then OUTDIR/summary.csv and
/// OUTDIR/batch.log (docs/outputs.md, "Batch runs"). Returns 0 when every row ran to its end, 1 when
/// any did not, 128 + the signal when stopped by SIGINT/SIGTERM; a bad table or deck throws
/// InputError before any run starts.
int batch_command(const CommandLine& cl);

}  // namespace pdamp
