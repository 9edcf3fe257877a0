#pragma once
// One signal of a run's history.csv: a node's displacement, velocity or acceleration along a DOF
// (columns `t`, then `N.ux N.uy N.uz N.vx ... N.az` per history node; deck.md section 4).
#include <string>
#include <vector>

namespace pdamp::post {

/// The column name of node `node`'s `kind` ('u' displacement, 'v' velocity, 'a' acceleration)
/// along `dof` (1 x, 2 y, 3 z): e.g. "12.uz".
std::string history_column(int node, int dof, char kind);

/// The history nodes of a history.csv header, in column order.
std::vector<int> history_nodes(const std::vector<std::string>& header);

struct HistorySignal {
  std::string column;     ///< e.g. "12.uz"
  std::vector<double> t;  ///< time units
  std::vector<double> x;  ///< length, length/time or length/time^2
};

/// Reads column history_column(node, dof, kind) and `t` of `path`. Throws InputError naming the
/// file, and the history nodes there are, when the column is missing.
HistorySignal read_history_signal(const std::string& path, int node, int dof, char kind);

/// The DOF (1..3) along which node `node`'s displacement varies most (largest max - min) in `path`:
/// the direction a ring-down moves in.
int most_moving_dof(const std::string& path, int node);

}  // namespace pdamp::post
