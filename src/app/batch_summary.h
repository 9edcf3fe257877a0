#pragma once
// The result of each row of `pdamp batch` and OUTDIR/summary.csv (docs/outputs.md, "Batch runs").
// The summary holds no wall times, so that it is byte-identical between runs, -j values and MPI
// rank counts; the timings go to batch.log.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/batch_table.h"
#include "solver/energy_ledger.h"

namespace pdamp {

enum class RowStatus { NotRun, Ok, Failed, InputError, Interrupted };

/// `ok`, `failed`, `input error`, `interrupted`, `not run`: the summary's status column.
const char* status_text(RowStatus status);

struct BatchRowResult {
  std::size_t row = 0;  ///< 0-based index into the table's rows
  RowStatus status = RowStatus::NotRun;
  std::string message;  ///< why it failed, was stopped or did not run; empty when ok
  int stop_signal = 0;  ///< SIGINT or SIGTERM when it was interrupted or kept from starting
  std::optional<long long> steps;
  std::optional<double> end_time;
  /// 3 per summary node (largest |ux|, |uy|, |uz| over history.csv); empty optionals where unknown.
  std::vector<std::optional<double>> peaks;
  std::optional<double> zeta, frequency;  ///< the ring-down, when it applies and succeeds
  std::string ringdown;                   ///< the analysed column (e.g. `1.uz`), or why there is no zeta
  /// w_external, e_dashpot, e_pp_normal, e_pp_friction, e_pw_normal, e_pw_friction, e_balance,
  /// e_dissipated at the end, then e_dissipated_second_half (NaN when there is no energy.csv); empty
  /// unless the row ran to its end.
  std::vector<double> energies;
  double wall_seconds = 0.0;  ///< batch.log only
  bool kept = false;          ///< the result of an earlier batch into the same folder (batch.log only)
  int rank = 0;               ///< the MPI rank that ran it (batch.log only)

  void set_energies(const EnergyLedger& e);
};

/// Appends e_dissipated_second_half to `result.energies`: the energy dissipated from the first
/// energy.csv output at or past half the run to its end (NaN without energy.csv).
void add_second_half_dissipation(const std::string& row_dir, BatchRowResult& result);

/// The history nodes that get peak columns: every row's *DATABASE_HISTORY_NODE, first seen first.
std::vector<int> summary_nodes(const std::vector<BatchRowFacts>& facts);

/// Reads the row's OUTDIR/<row>/history.csv (when the row writes one) for the peaks, and for a row
/// that ran to its end without forcing loads, the ring-down of the first history node's displacement
/// DOF with the largest peak (post::analyse_ringdown with its default options). Never throws for a
/// bad history: the reason goes into `ringdown`.
void analyse_row_history(const BatchRowFacts& facts, const std::vector<int>& nodes, const std::string& row_dir,
                         BatchRowResult& result);

/// Rows to bytes and back, exactly (numbers as shortest round-trip text), for the MPI gather and the
/// rows' result files (app/batch_resume.h). Throws InputError on bytes that are not such rows.
std::string serialize_results(const std::vector<BatchRowResult>& results);
std::vector<BatchRowResult> deserialize_results(const std::string& bytes);

/// The summary's text: a header, then one line per table row in table order (`results` is indexed
/// by row). Numbers exact (csv_number); a text cell holding a comma, quote or newline is quoted
/// (RFC 4180).
std::string summary_csv(const BatchTable& table, const std::vector<int>& nodes,
                        const std::vector<BatchRowResult>& results);

}  // namespace pdamp
