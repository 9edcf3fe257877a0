#include "post/history_signal.h"

#include <algorithm>

#include "core/error.h"
#include "post/csv_table.h"

namespace pdamp::post {
namespace {

std::string node_list(const std::vector<int>& nodes) {
  if (nodes.empty()) return "none";
  std::string text;
  for (std::size_t k = 0; k < nodes.size(); ++k) text += (k ? ", " : "") + std::to_string(nodes[k]);
  return text;
}

void require_column(const std::string& path, const std::vector<std::string>& header, const std::string& column,
                    int node) {
  if (std::find(header.begin(), header.end(), column) != header.end()) return;
  const std::vector<int> nodes = history_nodes(header);
  const bool known = std::find(nodes.begin(), nodes.end(), node) != nodes.end();
  throw InputError(path + ": no column " + column +
                   (known ? std::string() : ": node " + std::to_string(node) + " is not a *DATABASE_HISTORY_NODE") +
                   " (history nodes: " + node_list(nodes) + ")");
}

}  // namespace

std::string history_column(int node, int dof, char kind) {
  return std::to_string(node) + "." + kind + static_cast<char>('x' + (dof - 1));
}

std::vector<int> history_nodes(const std::vector<std::string>& header) {
  std::vector<int> nodes;
  for (const std::string& name : header) {
    const std::size_t dot = name.find('.');
    if (dot == std::string::npos || name.substr(dot) != ".ux") continue;
    try {
      std::size_t used = 0;
      const int id = std::stoi(name.substr(0, dot), &used);
      if (used == dot) nodes.push_back(id);
    } catch (const std::exception&) {
    }
  }
  return nodes;
}

HistorySignal read_history_signal(const std::string& path, int node, int dof, char kind) {
  if (dof < 1 || dof > 3) throw InputError("DOF " + std::to_string(dof) + ": expected 1 (x), 2 (y) or 3 (z)");
  HistorySignal s;
  s.column = history_column(node, dof, kind);
  const std::vector<std::string> header = read_csv_header(path);
  require_column(path, header, "t", node);
  require_column(path, header, s.column, node);
  CsvTable table = read_csv_table(path, {"t", s.column});
  s.t = std::move(table.columns[static_cast<std::size_t>(table.find("t"))]);
  s.x = std::move(table.columns[static_cast<std::size_t>(table.find(s.column))]);
  return s;
}

int most_moving_dof(const std::string& path, int node) {
  std::vector<std::string> columns;
  for (int dof = 1; dof <= 3; ++dof) columns.push_back(history_column(node, dof, 'u'));
  const std::vector<std::string> header = read_csv_header(path);
  for (const std::string& c : columns) require_column(path, header, c, node);
  const CsvTable table = read_csv_table(path, columns);
  int best = 3;
  double widest = -1.0;
  for (int dof = 1; dof <= 3; ++dof) {
    const auto& v = table.column(columns[static_cast<std::size_t>(dof - 1)]);
    if (v.empty()) continue;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    if (*hi - *lo > widest) {
      widest = *hi - *lo;
      best = dof;
    }
  }
  return best;
}

}  // namespace pdamp::post
