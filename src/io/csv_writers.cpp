#include "io/csv_writers.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "io/output_rows.h"
#include "io/whole_file.h"
#include "model/model.h"
#include "solver/run_view.h"

namespace pdamp {
namespace {

/// A CSV written while the run goes under `NAME.part` and renamed to NAME when the run ends (any
/// controlled way: finished, failed, stopped by a signal), so that a file with its final name is
/// always the whole of what the run wrote; a run killed outright leaves only the `.part`.
class CsvFile {
 public:
  /// `resume_rows` >= 0: a restart; the file (final or `.part`, whichever the stopped run left)
  /// keeps its header and first `resume_rows` rows and is appended to (docs/outputs.md, Restart).
  explicit CsvFile(const std::string& path, long long resume_rows = -1) : path_(path), part_(path + ".part") {
    std::error_code ec;
    if (resume_rows >= 0) {
      const std::string source = std::filesystem::exists(path) ? path : part_;
      std::ifstream in(source, std::ios::binary);
      std::string kept, line;
      long long lines = 0;
      while (lines < resume_rows + 1 && std::getline(in, line)) {
        kept += line + "\n";
        ++lines;
      }
      if (lines < resume_rows + 1)
        throw RunError("restart: " + source + " has " + std::to_string(lines > 0 ? lines - 1 : 0) +
                       " rows, the restart file expects " + std::to_string(resume_rows));
      in.close();
      std::ofstream(part_, std::ios::binary | std::ios::trunc) << kept;
      out_.open(part_, std::ios::binary | std::ios::app);
      resumed_ = true;
    } else {
      out_.open(part_, std::ios::binary | std::ios::trunc);
    }
    if (!out_) throw RunError("cannot write " + part_);
    // The final name now belongs to this run: an earlier run's file must not pose as its result.
    std::filesystem::remove(path_, ec);
  }
  bool resumed() const { return resumed_; }
  std::ofstream& out() { return out_; }
  /// After each row: a full disk shows as soon as the stream's buffer cannot be written out.
  void check() const {
    if (!out_) throw RunError("writing " + part_ + " failed (disk full?); it stays " + part_);
  }
  void flush() {
    out_.flush();
    check();
  }
  /// Renames the whole file to its final name; one that could not be written out stays `.part`.
  void close() {
    if (!out_.is_open()) return;
    flush();
    out_.close();
    rename_into_place(part_, path_);
  }

 private:
  std::string path_, part_;
  std::ofstream out_;
  bool resumed_ = false;
};

void write_header(std::ofstream& o, const std::vector<ColumnName>& names) {
  for (size_t k = 0; k < names.size(); ++k) o << (k ? "," : "") << names[k].name;
  o << "\n";
}

void write_row(std::ofstream& o, const std::vector<double>& row) {
  for (size_t k = 0; k < row.size(); ++k) o << (k ? "," : "") << csv_number(row[k]);
  o << "\n";
}

class HistoryWriter : public OutputWriter {
 public:
  HistoryWriter(const Model& model, const std::string& path, long long resume_rows)
      : model_(model), file_(path, resume_rows), columns_(history_columns(model)) {
    if (!file_.resumed()) write_header(file_.out(), history_column_names(columns_));
  }
  double interval() const override { return model_.outputs.history_interval; }
  void write(const RunView& run) override {
    history_row(run, columns_, row_);
    write_row(file_.out(), row_);
    file_.check();
  }
  void flush() override { file_.flush(); }
  void close(RunEnd) override { file_.close(); }

 private:
  const Model& model_;
  CsvFile file_;
  std::vector<HistoryColumn> columns_;
  std::vector<double> row_;
};

class EnergyWriter : public OutputWriter {
 public:
  EnergyWriter(const Model& model, const std::string& path, long long resume_rows)
      : model_(model), file_(path, resume_rows) {
    if (!file_.resumed()) write_header(file_.out(), energy_column_names());
  }
  double interval() const override { return model_.outputs.energy_interval; }
  void write(const RunView& run) override {
    energy_row(run, row_);
    write_row(file_.out(), row_);
    file_.check();
  }
  void flush() override { file_.flush(); }
  void close(RunEnd) override { file_.close(); }

 private:
  const Model& model_;
  CsvFile file_;
  std::vector<double> row_;
};

}  // namespace

std::string csv_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  // Shorten while the value still reads back exactly.
  for (int precision = 6; precision < 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buffer;
}

std::unique_ptr<OutputWriter> make_history_writer(const Model& model, const std::string& path, long long resume_rows) {
  return std::make_unique<HistoryWriter>(model, path, resume_rows);
}

std::unique_ptr<OutputWriter> make_energy_writer(const Model& model, const std::string& path, long long resume_rows) {
  return std::make_unique<EnergyWriter>(model, path, resume_rows);
}

}  // namespace pdamp
