#include "app/batch_resume.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/whole_file.h"

namespace pdamp {
namespace fs = std::filesystem;

namespace {

constexpr const char* kHeader = "pdamp batch row result 1";

std::string path_of(const std::string& row_dir) { return (fs::path(row_dir) / kRowResultFile).string(); }

}  // namespace

std::string row_result_key(const std::string& input_digest, const std::vector<int>& summary_nodes) {
  std::string key = input_digest + " nodes";
  for (const int n : summary_nodes) key += " " + std::to_string(n);
  return key;
}

void write_row_result(const std::string& row_dir, const std::string& key, const BatchRowResult& result) {
  if (result.status == RowStatus::NotRun || result.status == RowStatus::Interrupted) return;
  write_whole_file(path_of(row_dir), std::string(kHeader) + "\n" + key + "\n" + serialize_results({result}));
}

std::optional<BatchRowResult> kept_row_result(const std::string& row_dir, const std::string& key, std::size_t row) {
  std::ifstream in(path_of(row_dir), std::ios::binary);
  if (!in) return std::nullopt;
  std::string header, stored_key;
  if (!std::getline(in, header) || header != kHeader || !std::getline(in, stored_key) || stored_key != key)
    return std::nullopt;
  std::ostringstream rest;
  rest << in.rdbuf();
  try {
    const std::vector<BatchRowResult> results = deserialize_results(rest.str());
    if (results.size() != 1 || results[0].row != row || results[0].status == RowStatus::NotRun ||
        results[0].status == RowStatus::Interrupted)
      return std::nullopt;
    BatchRowResult kept = results[0];
    kept.kept = true;
    return kept;
  } catch (const std::exception&) {  // not a file this pdamp wrote whole: the row runs again
    return std::nullopt;
  }
}

void forget_row_result(const std::string& row_dir) {
  std::error_code ec;
  fs::remove(path_of(row_dir), ec);
}

}  // namespace pdamp
