#include "app/batch_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/batch_mpi.h"
#include "app/batch_summary.h"
#include "app/batch_table.h"
#include "app/run_job.h"
#include "app/stop_signals.h"
#include "core/error.h"
#include "core/text.h"
#include "io/whole_file.h"

namespace pdamp {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : "SIGTERM"; }

int parse_jobs(const CommandLine& cl) {
  if (!cl.has_option("-j")) return 1;
  const auto jobs = parse_real(cl.option("-j"));
  if (!jobs || *jobs < 1 || *jobs > 4096 || *jobs != static_cast<int>(*jobs))
    throw InputError("-j " + cl.option("-j") + ": expected a whole number of rows to run at once, >= 1");
  return static_cast<int>(*jobs);
}

// One row, start to end; never throws (what went wrong goes into the result).
void run_row(const std::string& deck, const BatchTable& table, std::size_t k, const BatchRowFacts& facts,
             const std::vector<int>& nodes, const std::string& out_dir, BatchRowResult& r) {
  const BatchRow& row = table.rows[k];
  RunRequest request;
  request.deck = deck;
  request.out_dir = out_dir + "/" + row.folder;
  request.overrides = row.overrides(table.parameters);
  request.terminal = false;
  const auto start = std::chrono::steady_clock::now();
  try {
    const RunOutcome outcome = run_job(request);
    r.status = RowStatus::Ok;
    r.steps = outcome.steps;
    r.end_time = outcome.end_time;
    r.set_energies(outcome.energy);
    add_second_half_dissipation(request.out_dir, r);
  } catch (const RunInterrupted& e) {
    r.status = RowStatus::Interrupted;
    r.message = e.what();
    r.stop_signal = e.status - 128;
  } catch (const InputError& e) {
    r.status = RowStatus::InputError;
    r.message = e.what();
  } catch (const RunError& e) {
    r.status = RowStatus::Failed;
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = RowStatus::Failed;
    r.message = std::string("internal error: ") + e.what();
  }
  if (r.status != RowStatus::InputError) {
    try {
      analyse_row_history(facts, nodes, request.out_dir, r);
    } catch (const std::exception& e) {
      r.ringdown = std::string("history not analysed: ") + e.what();
    }
  }
  r.wall_seconds = seconds_since(start);
}

std::string row_label(const BatchTable& table, std::size_t k) {
  return "row " + std::to_string(k + 1) + " (" + table.rows[k].folder + ")";
}

// batch.log: what ran where and how long it took (summary.csv holds no times).
void write_batch_log(const std::string& path, const std::string& deck, const BatchTable& table,
                     const std::string& out_dir, int ranks, bool mpi, int jobs,
                     const std::vector<BatchRowResult>& results, double validate_seconds, double run_seconds,
                     int status) {
  std::ofstream log(path);
  log << "pdamp batch\n"
      << "deck: " << deck << "\n"
      << "table: " << table.path << " (" << table.rows.size() << " rows)\n"
      << "output: " << out_dir << "\n"
      << "ranks: " << ranks << (mpi ? " (MPI)" : "") << "; rows at once per rank (-j): " << jobs << "\n"
      << "validation: " << format_significant(validate_seconds, 4) << " s (every row's deck read, nothing run)\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const BatchRowResult& r = results[k];
    log << row_label(table, k) << ": " << status_text(r.status);
    if (r.status != RowStatus::NotRun) log << ", " << format_significant(r.wall_seconds, 4) << " s, rank " << r.rank;
    if (!r.message.empty()) log << ": " << r.message;
    log << "\n";
  }
  log << "wall time of the runs: " << format_significant(run_seconds, 4) << " s\n"
      << "exit status: " << status << "\n";
  if (!log) throw RunError("cannot write " + path);
}

}  // namespace

int batch_command(const CommandLine& cl) {
  cl.accept_only({"--table", "-o", "-j"});
  if (cl.positional.size() != 1)
    throw InputError("batch: give exactly one deck (pdamp batch DECK --table PARAMS.csv [-o OUTDIR] [-j N])");
  if (!cl.overrides.empty())
    throw InputError("batch: -D is not taken; give the parameter a column of the table (one value per row)");
  if (!cl.has_option("--table")) throw InputError("batch: --table PARAMS.csv is required (one row per run)");
  const int jobs = parse_jobs(cl);
  const std::string deck = cl.positional[0];
  const std::string out_dir = cl.option("-o", default_output_dir(deck) + "_batch");

  BatchRanks ranks;
  const auto validate_start = std::chrono::steady_clock::now();
  BatchTable table;
  std::vector<BatchRowFacts> facts;
  try {
    // Every rank reads and checks the whole table: the same input gives every rank the same verdict.
    table = read_batch_table(cl.option("--table"));
    facts = validate_batch_table(table, deck, jobs);
  } catch (const InputError&) {
    if (ranks.rank() != 0) return 2;  // rank 0 says why
    throw;
  }
  const double validate_seconds = seconds_since(validate_start);
  const std::vector<int> nodes = summary_nodes(facts);

  const StopSignals stop_signals;
  const auto run_start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  const bool made = fs::is_directory(out_dir);
  if (!ranks.all(made)) {
    if (!made)
      throw RunError("cannot create the output folder " + out_dir + (ec ? ": " + ec.message() : std::string()));
    return 1;
  }

  // This rank's rows: r, r + P, r + 2P, ...; its threads take them in order.
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(ranks.rank()); k < table.rows.size();
       k += static_cast<std::size_t>(ranks.size()))
    mine.push_back(k);
  std::vector<BatchRowResult> results(mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i) {
    results[i].row = mine[i];
    results[i].rank = ranks.rank();
  }
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const std::string rank_prefix = ranks.size() > 1 ? "[rank " + std::to_string(ranks.rank()) + "] " : "";
  auto work = [&] {
    for (;;) {
      if (stop_requested()) return;  // rows not started stay `not run`
      const std::size_t i = next++;
      if (i >= mine.size()) return;
      const std::size_t k = mine[i];
      run_row(deck, table, k, facts[k], nodes, out_dir, results[i]);
      const BatchRowResult& r = results[i];
      std::ostringstream line;
      line << rank_prefix << row_label(table, k) << ": " << status_text(r.status) << ", "
           << format_significant(r.wall_seconds, 4) << " s";
      if (!r.message.empty()) line << ": " << r.message;
      const std::lock_guard<std::mutex> lock(print);
      std::cout << line.str() << std::endl;
    }
  };
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(mine.size(), static_cast<std::size_t>(jobs)));
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (const int signal = stop_requested()) {
    for (BatchRowResult& r : results)
      if (r.status == RowStatus::NotRun) {
        r.stop_signal = signal;
        r.message = std::string("the batch was stopped by ") + signal_name(signal) + " before it started";
      }
  }

  // Rank 0 puts the rows in table order and writes the summary (the same bytes for any -j and any
  // number of ranks: every number travels as its exact shortest text).
  const std::vector<std::string> parts = ranks.gather(serialize_results(results));
  int status = 0;
  if (ranks.rank() == 0) {
    try {
      std::vector<BatchRowResult> all(table.rows.size());
      std::vector<char> seen(table.rows.size(), 0);
      for (const std::string& part : parts)
        for (BatchRowResult& r : deserialize_results(part)) {
          seen.at(r.row) = 1;
          all[r.row] = std::move(r);
        }
      int signal = 0;
      std::size_t ok = 0, not_ok = 0;
      for (std::size_t k = 0; k < all.size(); ++k) {
        if (!seen[k]) throw std::runtime_error("batch: no result came back for row " + std::to_string(k + 1));
        if (all[k].stop_signal && !signal) signal = all[k].stop_signal;
        (all[k].status == RowStatus::Ok ? ok : not_ok)++;
      }
      status = signal ? 128 + signal : not_ok ? 1 : 0;
      const std::string summary_path = out_dir + "/summary.csv";
      write_whole_file(summary_path, summary_csv(table, nodes, all));
      write_batch_log(out_dir + "/batch.log", deck, table, out_dir, ranks.size(), ranks.mpi(), jobs, all,
                      validate_seconds, seconds_since(run_start), status);
      std::cout << "pdamp: batch " << (signal ? std::string("stopped by ") + signal_name(signal) : "done") << ", " << ok
                << " of " << all.size() << " rows ok; summary in " << summary_path << std::endl;
      if (signal)
        std::cerr << "pdamp: stopped by " << signal_name(signal)
                  << ": rows under way wrote restart files, rows not started were not run (see summary.csv)\n";
    } catch (const std::exception& e) {
      std::cerr << "pdamp: run failed: " << e.what() << "\n";
      status = 1;
    }
  }
  return ranks.broadcast(status);
}

}  // namespace pdamp
