#include "post/csv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include "core/error.h"
#include "core/text.h"

namespace pdamp::post {
namespace {

std::string list_names(const std::vector<std::string>& names) {
  std::string text;
  const std::size_t shown = std::min<std::size_t>(names.size(), 12);
  for (std::size_t k = 0; k < shown; ++k) text += (k ? ", " : "") + names[k];
  if (names.size() > shown) text += ", ... (" + std::to_string(names.size()) + " in all)";
  return text;
}

// The fast path (from_chars, no allocation) covers what pdamp writes; parse_real takes the rest
// (blanks, a leading '+', Fortran D exponents).
bool parse_field(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) {
    const auto slow = parse_real(text);
    if (!slow) return false;
    value = *slow;
  }
  return std::isfinite(value);
}

}  // namespace

std::size_t CsvTable::rows() const {
  for (const auto& c : columns)
    if (!c.empty()) return c.size();
  return 0;
}

int CsvTable::find(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const int k = find(name);
  if (k < 0) throw InputError(path + ": no column '" + name + "' (the columns are " + list_names(names) + ")");
  return columns[static_cast<std::size_t>(k)];
}

std::vector<std::string> read_csv_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (does it exist?)");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank(line)) continue;
    std::vector<std::string_view> fields;
    split_csv_line(line, fields);
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      names.push_back(trim(fields[k]));
      if (names.back().empty())
        throw InputError(SourceLocation{path, line_number}, "", "",
                         "header: column " + std::to_string(k + 1) + " has no name");
      if (!seen.insert(names.back()).second)
        throw InputError(SourceLocation{path, line_number}, "", "",
                         "header: column '" + names.back() + "' appears twice");
    }
    return names;
  }
  throw InputError(path + ": the file is empty (expected a header line of column names)");
}

CsvTable read_csv_table(const std::string& path, const std::vector<std::string>& only) {
  CsvTable table;
  table.path = path;
  table.names = read_csv_header(path);
  table.columns.resize(table.names.size());
  std::vector<char> wanted(table.names.size(), only.empty() ? 1 : 0);
  for (const std::string& name : only) {
    const int k = table.find(name);
    if (k < 0) table.column(name);  // throws, naming the file, the column and those there are
    wanted[static_cast<std::size_t>(k)] = 1;
  }

  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::string line;
  std::vector<std::string_view> fields;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank(line)) continue;
    if (!header_seen) {
      header_seen = true;  // read_csv_header has checked it
      continue;
    }
    split_csv_line(line, fields);
    const SourceLocation where{path, line_number};
    if (fields.size() != table.names.size())
      throw InputError(where, "", "",
                       "the row has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(table.names.size()) +
                           (fields.size() < table.names.size() ? " (a truncated file?)" : ""));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (!wanted[k]) continue;
      double value = 0.0;
      if (!parse_field(fields[k], value))
        throw InputError(where, "", "",
                         "column " + table.names[k] + ": '" + trim(fields[k]) + "' is not a finite number");
      table.columns[k].push_back(value);
    }
  }
  if (in.bad()) throw InputError(path + ": reading the file failed");
  return table;
}

}  // namespace pdamp::post
