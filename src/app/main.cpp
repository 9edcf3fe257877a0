// The `pdamp` command line: the only place that turns errors into exit statuses
// (0 done, 1 the run failed, 2 bad input).
#include <iostream>

#include "app/batch_command.h"
#include "app/command_line.h"
#include "app/frf_command.h"
#include "app/plot_command.h"
#include "app/ringdown_command.h"
#include "app/run_command.h"
#include "contact/contact_laws.h"
#include "core/error.h"
#include "core/text.h"
#include "deck/deck_reader.h"
#include "io/output_folder.h"
#include "model/model_summary.h"
#include "parallel/mpi_session.h"
#include "solver/time_step.h"
#include "viz/render.h"

#ifndef PDAMP_VERSION
#define PDAMP_VERSION "unknown"
#endif

namespace pdamp {
namespace {

const char* kUsage = R"(pdamp: explicit particle-damping simulation

Usage:
  pdamp run DECK [-o OUTDIR] [-D name=value]... [--threads N] [--restart FILE] [--force]
            [--imbalance X]
                                        run a deck; outputs in OUTDIR (default: the deck's
                                        name without extension, beside the deck): a new or
                                        empty folder or an earlier run's (marked by its
                                        pdamp.outputs); --force writes beside other files,
                                        never over them; --restart
                                        continues from a restart_NNNNNN.h5 of the same deck;
                                        --threads N (default: OMP_NUM_THREADS, else 1) runs
                                        the phases big enough to gain on N threads, with the
                                        same bits out for any N; --thread-every-phase threads
                                        every phase whatever its size; under mpirun -np P, one
                                        run over P ranks (whole cavities per rank, placed again
                                        when the heaviest passes --imbalance X times the mean,
                                        default 1.1; a cavity too big for one rank split in
                                        space over all), the serial run's trajectories
  pdamp check DECK [-D name=value]...   read and validate a deck, print the model summary
  pdamp render OUTDIR [--every K] [--size WxH] [--movie FILE.mp4] [--fps F]
                                        PNG frames of a run's *DATABASE_VTK output in
                                        OUTDIR/render (no display needed); --movie needs ffmpeg
  pdamp frf OUTDIR [OUTDIR2] [--node N] [--dof D] [--measured FILE.csv] [--plot yes|no]
                                        steady-state response per dwell of a stepped sweep:
                                        frf.csv, frf.png, peak_frequency and peak_amplitude
  pdamp ringdown OUTDIR [--node N] [--dof D] [--signal u|v|a] [--g VALUE] [--t0 T]
                 [--trim PERIODS] [--window PERIODS] [--plot yes|no]
                                        damping from the Hilbert envelope of a free decay:
                                        zeta, frequency, ringdown.csv, damping_vs_amplitude.csv
  pdamp plot FILE.csv... --x COL --y COL [--y COL]... -o OUT.png [--label L]... [--title T]
             [--x-label L] [--y-label L] [--log-x] [--log-y] [--points] [--size WxH]
             [--legend top-right|top-left|bottom-right|bottom-left]
                                        a line plot of CSV columns (one series per file and
                                        --y column): histories, energies, batch summaries
  pdamp batch DECK --table PARAMS.csv [-o OUTDIR] [-j N] [--force]
                                        one run per row of PARAMS.csv (a header of the deck's
                                        *PARAMETER names, optional column `name`), each in
                                        OUTDIR/<name or row_NNN>, then OUTDIR/summary.csv;
                                        OUTDIR default: the deck's output folder + "_batch",
                                        beside the deck; -j N rows at once; under mpirun the
                                        rows are shared among the ranks
  pdamp --help                          this text
  pdamp --version                       the version

A deck follows LS-DYNA keyword conventions; docs/keywords.md is the keyword manual and
docs/outputs.md describes what a run writes and what `pdamp render` draws.
Exit status: 0 done, 1 the run failed, 2 bad input, 130/143 stopped by SIGINT/SIGTERM
(a restart file was written).
)";

int check(const CommandLine& cl) {
  cl.accept_only({});
  if (cl.positional.size() != 1) throw InputError("check: give exactly one deck (pdamp check DECK)");
  DeckOptions options;
  options.overrides = cl.overrides;
  const Model model = read_deck(cl.positional[0], options);
  const ContactLaws laws = select_contact_laws(model);  // validates what each law needs
  write_model_summary(model, laws.summary, std::cout);
  const TimeStepChoice step = choose_time_step(model);  // refuses DTADAPT with DTINIT, as run does
  std::cout << "Time step: " << step.explanation << " (governed by the " << step.governs << ")\n";
  std::cout << "Steps: " << format_significant(step.steps, 6) << " to the end\n";
  for (const std::string& w : step.warnings) std::cout << "Warning: " << w << "\n";
  std::cout << "Deck OK\n";
  return 0;
}

int render(const CommandLine& cl) {
  cl.accept_only({"--every", "--size", "--movie", "--fps"});
  if (cl.positional.size() != 1) throw InputError("render: give exactly one output folder (pdamp render OUTDIR)");
  viz::RenderOptions options;
  options.out_dir = cl.positional[0];
  refuse_unowned_outputs(options.out_dir, render_outputs_layout());
  if (cl.has_option("--every")) {
    const auto every = parse_real(cl.option("--every"));
    if (!every || *every < 1 || *every > 1e9 || *every != static_cast<int>(*every))
      throw InputError("--every " + cl.option("--every") + ": expected a whole number >= 1");
    options.every = static_cast<int>(*every);
  }
  if (cl.has_option("--size") && !viz::parse_size(cl.option("--size"), options.width, options.height))
    throw InputError("--size " + cl.option("--size") + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  if (cl.has_option("--fps")) {
    const auto fps = parse_real(cl.option("--fps"));
    if (!fps || !(*fps > 0)) throw InputError("--fps " + cl.option("--fps") + ": expected a number > 0");
    options.fps = *fps;
  }
  options.movie = cl.option("--movie");
  const viz::RenderReport r = viz::render_frames(options);
  std::cout << "frames: " << r.frames << "\nsize: " << options.width << "x" << options.height
            << "\nfirst_frame_seconds: " << format_significant(r.first_frame_seconds, 3)
            << "\nseconds_per_frame: " << format_significant(r.seconds_per_frame, 3)
            << "\ndraw_seconds_per_frame: " << format_significant(r.draw_seconds_per_frame, 3)
            << "\nseconds: " << format_significant(r.seconds, 3) << "\ndisplay: " << r.display
            << (r.started_xvfb ? " (Xvfb)" : "") << "\nfolder: " << r.folder << "\n";
  if (!options.movie.empty()) std::cout << "movie: " << options.movie << "\n";
  return 0;
}

int dispatch(const CommandLine& cl) {
  if (cl.has_option("--version")) {
    std::cout << "pdamp " << PDAMP_VERSION << "\n";
    return 0;
  }
  if (cl.has_option("--help") || cl.command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (cl.command.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (cl.command == "check") return check(cl);
  if (cl.command == "run") return run_command(cl);
  if (cl.command == "batch") return batch_command(cl);
  if (cl.command == "render") return render(cl);
  if (cl.command == "frf") return frf_command(cl);
  if (cl.command == "ringdown") return ringdown_command(cl);
  if (cl.command == "plot") return plot_command(cl);
  throw InputError("unknown command '" + cl.command + "' (see pdamp --help)");
}

}  // namespace
}  // namespace pdamp

int main(int argc, char** argv) {
  // Under mpirun, every rank meets the same bad input or failure (the ranks agree on it): rank 0
  // alone says so. An internal error may be one rank's own, so every rank reports its own.
  const bool prints = pdamp::announced_rank() == 0;
  const pdamp::MpiSession session;
  try {
    return pdamp::dispatch(pdamp::CommandLine::parse(argc, argv));
  } catch (const pdamp::RunInterrupted& e) {
    if (prints) std::cerr << "pdamp: " << e.what() << "\n";
    return e.status;
  } catch (const pdamp::InputError& e) {
    if (prints) std::cerr << "pdamp: error: " << e.what() << "\n";
    return 2;
  } catch (const pdamp::RunError& e) {
    if (prints) std::cerr << "pdamp: run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pdamp: internal error: " << e.what() << "\n";
    return 1;
  }
}
