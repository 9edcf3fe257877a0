#pragma once
// The columns and row values of the history and energy outputs, shared by history.csv /
// energy.csv (csv_writers.cpp) and results.h5 (hdf5_writer.cpp) so both always hold the same numbers.
#include <string>
#include <vector>

namespace pdamp {

class Model;
class RunView;
struct ParticleState;

/// One history node's block of columns.
struct HistoryColumn {
  int node = 0;
  bool carries_cavity = false;  // adds N.rx N.ry N.rz
};

/// The history nodes of `*DATABASE_HISTORY_NODE`, in deck order.
std::vector<HistoryColumn> history_columns(const Model& model);

/// Kind of quantity of a column, for unit labels.
enum class Quantity { Time, Length, Velocity, Acceleration, Force, Energy };

struct ColumnName {
  std::string name;
  Quantity quantity;
};

/// `t`, then per node N: N.ux N.uy N.uz N.vx N.vy N.vz N.ax N.ay N.az [N.rx N.ry N.rz].
std::vector<ColumnName> history_column_names(const std::vector<HistoryColumn>& columns);
/// The values of those columns now, `t` first.
void history_row(const RunView& run, const std::vector<HistoryColumn>& columns, std::vector<double>& row);

/// The frames' particle order, ascending node id, so that entry k is the same particle in every
/// frame whatever the solver's (spatially sorted) order. Shared by the VTK and HDF5 frames.
void frame_order(const ParticleState& particles, std::vector<size_t>& order);

/// `t, ke_particles, ..., e_balance` (deck.md section 4).
const std::vector<ColumnName>& energy_column_names();
/// The values of those columns now, `t` first.
void energy_row(const RunView& run, std::vector<double>& row);

}  // namespace pdamp
