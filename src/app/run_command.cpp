#include "app/run_command.h"

#include <iostream>

#include "app/stop_signals.h"
#include "core/error.h"
#include "core/text.h"

namespace pdamp {

int run_command(const CommandLine& cl) {
  cl.accept_only({"-o", "--threads", "--restart"});
  if (cl.positional.size() != 1) throw InputError("run: give exactly one deck (pdamp run DECK [-o OUTDIR])");
  if (cl.has_option("--threads")) {
    const auto threads = parse_real(cl.option("--threads"));
    if (!threads || *threads < 1 || *threads != static_cast<int>(*threads))
      throw InputError("--threads " + cl.option("--threads") + ": expected a whole number >= 1");
  }
  RunRequest request;
  request.deck = cl.positional[0];
  request.out_dir = cl.option("-o");
  request.overrides = cl.overrides;
  request.restart = cl.option("--restart");
  const StopSignals stop_signals;
  const RunOutcome r = run_job(request);
  std::cout << "pdamp: done, " << r.steps << " steps to t = " << format_real(r.end_time) << " in "
            << format_significant(r.wall_seconds, 4) << " s; outputs in " << r.out_dir << "\n";
  return 0;
}

}  // namespace pdamp
