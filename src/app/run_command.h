#pragma once
#include "app/command_line.h"
#include "app/run_job.h"

namespace pdamp {

/// `pdamp run DECK [-o OUTDIR] [-D name=value]... [--threads N] [--restart FILE]` (app/run_job.h
/// says what happens on bad input, a failure and a stop signal).
int run_command(const CommandLine& cl);

}  // namespace pdamp
