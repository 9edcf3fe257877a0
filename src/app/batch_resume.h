#pragma once
// A batch run again into its folder takes up where it stopped (docs/outputs.md, "Batch runs"): each
// row that ended (ok, failed or an input error) left its result in ROW/batch_row.txt, and a row
// whose inputs are unchanged keeps it instead of running twice; a row killed or stopped part way
// left none and runs again from its start.
#include <optional>
#include <string>
#include <vector>

#include "app/batch_summary.h"

namespace pdamp {

inline constexpr const char* kRowResultFile = "batch_row.txt";

/// What a kept result must have been computed from: the row's deck and values
/// (BatchRowFacts::input_digest) and the summary's history nodes (the peak columns).
std::string row_result_key(const std::string& input_digest, const std::vector<int>& summary_nodes);

/// Writes `row_dir`/batch_row.txt for a row that ended; nothing for one interrupted or not run.
void write_row_result(const std::string& row_dir, const std::string& key, const BatchRowResult& result);

/// The result an earlier batch left in `row_dir` for row `row` under `key`, or nothing (no file, a
/// different key or row, a file that does not read).
std::optional<BatchRowResult> kept_row_result(const std::string& row_dir, const std::string& key, std::size_t row);

/// Removes `row_dir`/batch_row.txt before the row runs: a run cut short must not leave an earlier
/// result beside its new, partial outputs.
void forget_row_result(const std::string& row_dir);

}  // namespace pdamp
