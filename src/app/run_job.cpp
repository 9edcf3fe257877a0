#include "app/run_job.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/progress.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "core/text.h"
#include "deck/deck_reader.h"
#include "io/csv_writers.h"
#include "io/hdf5_writer.h"
#include "io/output_folder.h"
#include "io/output_writer.h"
#include "io/restart_writer.h"
#include "io/run_log.h"
#include "io/sweep_table.h"
#include "io/vtk_writer.h"
#include "model/model_summary.h"
#include "solver/explicit_solver.h"

#ifndef PDAMP_VERSION
#define PDAMP_VERSION "unknown"
#endif

namespace pdamp {
namespace fs = std::filesystem;

namespace {

/// The outputs of schedule entry `name` that the run folder's files hold, or `missing`.
long long written_of(const std::vector<ScheduleEntryState>& entries, const std::string& name, long long missing) {
  for (const ScheduleEntryState& e : entries)
    if (e.name == name) return e.written;
  return missing;
}

/// The outputs of `name` that the run folder's files hold at the restart, or -1 (fresh files).
long long resume_count(const RestartData* restart, const std::string& name) {
  return restart ? written_of(restart->schedule, name, -1) : -1;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string default_output_dir(const std::string& deck) {
  const fs::path p(deck);
  return (p.parent_path() / p.stem()).string();
}

namespace {

/// The restart file of --restart, checked against this model and restored into the solver; null
/// for a fresh run.
std::unique_ptr<RestartData> restore_restart(const RunRequest& request, const ModelFingerprint& fingerprint,
                                             ExplicitSolver& solver) {
  if (request.restart.empty()) return nullptr;
  auto restart = std::make_unique<RestartData>(read_restart(request.restart));
  if (restart->fingerprint.hash != fingerprint.hash) {
    const std::string differences = fingerprint_differences(restart->fingerprint.facts, fingerprint.facts);
    throw InputError("--restart " + request.restart + ": written for a different model (" +
                     (restart->fingerprint.facts.empty() || differences.empty()
                          ? std::string("particles, nodes, time step or output requests differ")
                          : differences) +
                     ")");
  }
  try {
    solver.restore_state(restart->solver);
  } catch (const RunError& e) {  // a file that does not fit this model is bad input: nothing is written
    throw InputError("--restart " + request.restart + ": " + e.what());
  }
  return restart;
}

/// The threads the solver gets: those asked, but no more than the machine's cores unless every
/// phase is to be threaded as asked (oversubscribed threads wait for the scheduler at each step).
ThreadPlan thread_plan(const RunRequest& request) {
  ThreadPlan plan{request.threads, request.thread_every_phase};
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  if (!plan.every_phase && cores > 0) plan.threads = std::min(plan.threads, cores);
  return plan;
}

/// How many threads each phase runs on, and why (explicit_solver.h: each phase by its size).
std::string threads_account(const RunRequest& request, const ExplicitSolver& solver) {
  std::string text = std::to_string(request.threads) + " asked (" + request.threads_from + ")";
  if (solver.threads() < request.threads)
    text += ", " + std::to_string(solver.threads()) + " used (this machine's cores)";
  const std::string same = "; the results are the same bits for any thread count";
  if (solver.threads() == 1) return text + same;
  if (request.thread_every_phase) return text + "; every phase on all of them (--thread-every-phase)" + same;
  return text + "; particle loops on " + std::to_string(solver.loop_threads()) + " (threaded from " +
         std::to_string(kThreadedLoopsFromParticles) + " particles), contact pass on " +
         std::to_string(solver.contact_threads()) + " at the first list build (threaded from " +
         std::to_string(kThreadedContactsFromEntries) + " list entries or " +
         std::to_string(kThreadedContactsFromTouching) + " touching pairs, chosen again at each build)" + same;
}

/// DTADAPT 1: each change of the step since the last call, in the log (the first kLoggedChanges).
void log_step_changes(RunLog& log, const ExplicitSolver& solver, size_t& logged) {
  constexpr size_t kLoggedChanges = 200;
  const std::vector<StepChange>& changes = solver.step_changes();
  for (; logged < changes.size(); ++logged) {
    if (logged >= kLoggedChanges) continue;
    const StepChange& c = changes[logged];
    log.line("Step at t = " + format_real(c.time) + " (step " + std::to_string(c.step) +
             "): " + format_significant(c.from) + " -> " + format_significant(c.to) + ", impact speed measured " +
             format_significant(c.measured_speed) + " (the fastest listed pair or wall), x VMARGIN " +
             format_significant(solver.model().controls.speed_margin) + " <= ladder speed " +
             format_significant(c.rung_speed) + (logged + 1 == kLoggedChanges ? "; later changes not logged" : ""));
  }
}

/// The log's account of the run before its first step: the model, the laws, the step.
void log_run_setup(RunLog& log, const RunRequest& request, const ExplicitSolver& solver, const TimeStepChoice& step,
                   bool restarted) {
  if (restarted) {
    log.line("");
    log.line("Restarted from " + request.restart + " at t = " + format_real(solver.time()) + " (step " +
             std::to_string(solver.steps()) + ")");
  }
  std::ostringstream summary;
  write_model_summary(solver.model(), solver.laws().summary, summary);
  log.section("Model", summary.str());
  std::string slots;
  for (const std::string& name : solver.laws().slot_names) slots += (slots.empty() ? "" : ", ") + name;
  log.line("Contact laws: " + solver.law_description() + "; history per contact: " + slots);
  log.line("Time step: " + step.explanation + " (governed by the " + step.governs + ")");
  for (const std::string& w : step.warnings) {
    log.line("Warning: " + w);
    std::cerr << "pdamp: warning: " << w << "\n";
  }
  if (solver.adaptive_step())
    log.line(
        "Adaptive step (DTADAPT 1): chosen again at each neighbour-list build from the measured impact speed x "
        "VMARGIN " +
        format_significant(solver.model().controls.speed_margin) + ", among the automatic steps at " +
        std::to_string(kLadderRungs) + " speeds from " + format_significant(kLadderBottom) +
        " to 128 x the speed above; now " + format_significant(solver.dt()));
  log.line("Threads: " + threads_account(request, solver));
  log.line("Neighbour skin: " + format_real(solver.skin()));
}

/// One writer per output the deck requests, continuing a restarted run's counts.
/// `restart` null: fresh files (a fresh run, or a restart into a new folder).
void add_writers(OutputSchedule& schedule, const Model& model, const std::string& out_dir,
                 const ModelFingerprint& fingerprint, const RestartData* restart) {
  const OutputRequests& o = model.outputs;
  if (o.history_interval > 0 && !o.history_nodes.empty())
    schedule.add(make_history_writer(model, out_dir + "/history.csv", resume_count(restart, "history")), "history");
  if (o.energy_interval > 0)
    schedule.add(make_energy_writer(model, out_dir + "/energy.csv", resume_count(restart, "energy")), "energy");
  if (o.vtk_interval > 0) schedule.add(make_vtk_writer(model, out_dir, resume_count(restart, "vtk")), "vtk");
  if (o.hdf5_interval > 0)
    schedule.add(make_hdf5_writer(model, out_dir, PDAMP_VERSION, resume_count(restart, "hdf5")), "hdf5");
  if (o.restart_interval > 0)
    schedule.add(
        make_restart_writer(model, out_dir, schedule, fingerprint, std::max(0LL, resume_count(restart, "restart"))),
        "restart");
}

/// A stop signal arrived after a complete step: save it, close what was written, and stop.
[[noreturn]] void stop_on_signal(int signal, ExplicitSolver& solver, OutputSchedule& schedule, RunLog& log,
                                 Progress& progress, const std::string& out_dir, const ModelFingerprint& fingerprint,
                                 double wall_seconds) {
  const std::string path = restart_path(out_dir, written_of(schedule.state(), "restart", 0));
  write_restart(path, {fingerprint, solver.save_state(), schedule.state()});
  progress.finish();
  schedule.close(RunEnd::Interrupted);
  const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
  const std::string when = "t = " + format_real(solver.time());
  log.line("Stopped by " + name + " at " + when + " (step " + std::to_string(solver.steps()) + "); restart file " +
           path);
  log.performance(solver, wall_seconds);
  throw RunInterrupted("stopped by " + name + " at " + when + "; continue with --restart " + path, 128 + signal);
}

/// The folder that holds the --restart file.
std::string restart_folder(const RunRequest& request) {
  const fs::path folder = fs::path(request.restart).parent_path();
  return folder.empty() ? "." : folder.string();
}

/// Where the outputs go: -o, else the folder of the restart file continued, else beside the deck.
std::string output_folder(const RunRequest& request) {
  if (!request.out_dir.empty()) return request.out_dir;
  return request.restart.empty() ? default_output_dir(request.deck) : restart_folder(request);
}

}  // namespace

RunOutcome run_job(const RunRequest& request) {
  DeckOptions options;
  options.overrides = request.overrides;
  const Model model = read_deck(request.deck, options);
  const TimeStepChoice step = choose_time_step(model);
  ExplicitSolver solver(model, step, thread_plan(request));
  const ModelFingerprint fingerprint = model_fingerprint(model, step.dt);
  const std::unique_ptr<RestartData> restart = restore_restart(request, fingerprint, solver);

  // Only now, with the input sound, does anything reach the disk.
  RunOutcome outcome;
  outcome.out_dir = output_folder(request);
  const std::string& out_dir = outcome.out_dir;
  // A restart into another folder starts a new output set there, its first outputs at the restart.
  std::error_code ec;
  const bool in_place = restart && fs::equivalent(restart_folder(request), out_dir, ec);
  claim_output_folder(out_dir, run_folder_layout(), request.force);
  RunLog log(out_dir + "/pdamp.log", in_place);
  log_run_setup(log, request, solver, step, restart != nullptr);
  if (restart && !in_place)
    log.line("Outputs: a new set in this folder, from t = " + format_real(solver.time()) +
             " (their first row); the run's earlier outputs stay in " + restart_folder(request));
  write_sweep_table(model, out_dir + "/sweep.csv");
  OutputSchedule schedule;
  add_writers(schedule, model, out_dir, fingerprint, in_place ? restart.get() : nullptr);
  if (restart) schedule.restore(restart->schedule, in_place);

  Progress progress(
      model.controls.end_time, model.controls.end_cycle, [&](const std::string& text) { log.line(text); },
      request.terminal);
  const auto wall_start = std::chrono::steady_clock::now();
  // The outputs between steps are the step's last phase in the log's performance table.
  size_t logged_changes = 0;
  auto write_outputs = [&] {
    log_step_changes(log, solver, logged_changes);
    solver.timer().start();
    schedule.write_due(solver);
    solver.timer().mark(Phase::Outputs);
  };
  try {
    if (!restart) write_outputs();
    if (restart && !in_place) {
      solver.timer().start();
      schedule.start_new_folder(solver);
      solver.timer().mark(Phase::Outputs);
    }
    while (!solver.finished()) {
      solver.step();
      write_outputs();
      progress.update(solver.time(), solver.steps());
      if (const int signal = stop_requested())
        stop_on_signal(signal, solver, schedule, log, progress, out_dir, fingerprint, seconds_since(wall_start));
    }
    progress.finish();
    schedule.finish(solver);
    schedule.close(RunEnd::Finished);
  } catch (const RunError& e) {
    progress.finish();
    std::string also;
    try {
      schedule.close(RunEnd::Failed);
    } catch (const RunError& closing) {  // the cause above comes first; a full disk may fail both
      if (std::string(closing.what()) != e.what()) also = std::string("; closing the outputs: ") + closing.what();
    }
    log.line(std::string("Run failed: ") + e.what() + also);
    log.performance(solver, seconds_since(wall_start));
    throw;
  }
  outcome.wall_seconds = seconds_since(wall_start);
  log.energy_balance(solver.energy());
  log.performance(solver, outcome.wall_seconds);
  outcome.steps = solver.steps();
  outcome.end_time = solver.time();
  outcome.particles = static_cast<long long>(solver.particles().size());
  outcome.energy = solver.energy();
  return outcome;
}

}  // namespace pdamp
