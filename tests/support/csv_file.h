#pragma once
// A CSV file that pdamp wrote, read back by a test without pdamp's own readers: as cells of text
// (RFC 4180 quoting), with columns found by their header name, or as numbers.
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/file_text.h"

namespace pdamp::test {

/// `text` as rows of cells: commas separate cells, "..." quotes a cell (commas and newlines in it
/// kept, "" for a quote), a newline ends a row; no row for a final newline.
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool in_quotes = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_quotes) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') {
        rows.back().back() += '"';
        ++k;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

/// A CSV file's cells as text; row 0 is the header.
struct CsvCells {
  std::string path;  ///< for messages
  std::vector<std::vector<std::string>> rows;

  /// The header's column `name`; the test fails when there is none.
  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < rows.at(0).size(); ++k)
      if (rows[0][k] == name) return k;
    FAIL(path << " has no column " << name);
    return 0;
  }
  /// The cell of `row` (1: the first row after the header) in column `name`.
  const std::string& at(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }
};

inline CsvCells read_csv_cells(const std::filesystem::path& path) {
  return {path.string(), parse_csv(read_file(path))};
}

/// A CSV file of numbers: the header's names and each further row's values.
struct CsvNumbers {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// The header, and every further row's cells read with strtod.
inline CsvNumbers read_csv_numbers(const std::filesystem::path& path) {
  const std::vector<std::vector<std::string>> cells = parse_csv(read_file(path));
  CsvNumbers csv;
  if (cells.empty()) return csv;
  csv.columns = cells[0];
  for (std::size_t r = 1; r < cells.size(); ++r) {
    std::vector<double> row;
    for (const std::string& cell : cells[r]) row.push_back(std::strtod(cell.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace pdamp::test
