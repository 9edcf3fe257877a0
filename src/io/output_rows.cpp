#include "io/output_rows.h"

#include <algorithm>
#include <numeric>

#include "model/model.h"
#include "solver/run_view.h"

namespace pdamp {

std::vector<HistoryColumn> history_columns(const Model& model) {
  std::vector<HistoryColumn> columns;
  for (const HistoryNode& h : model.outputs.history_nodes) {
    HistoryColumn c;
    c.node = h.node;
    for (const Cavity& cav : model.cavities) c.carries_cavity = c.carries_cavity || cav.master_node == h.node;
    columns.push_back(c);
  }
  return columns;
}

std::vector<ColumnName> history_column_names(const std::vector<HistoryColumn>& columns) {
  std::vector<ColumnName> names{{"t", Quantity::Time}};
  const struct {
    const char* suffix;
    Quantity quantity;
  } kinematic[] = {{"ux", Quantity::Length},       {"uy", Quantity::Length},       {"uz", Quantity::Length},
                   {"vx", Quantity::Velocity},     {"vy", Quantity::Velocity},     {"vz", Quantity::Velocity},
                   {"ax", Quantity::Acceleration}, {"ay", Quantity::Acceleration}, {"az", Quantity::Acceleration}};
  for (const HistoryColumn& c : columns) {
    const std::string prefix = std::to_string(c.node) + ".";
    for (const auto& k : kinematic) names.push_back({prefix + k.suffix, k.quantity});
    if (c.carries_cavity)
      for (const char* q : {"rx", "ry", "rz"}) names.push_back({prefix + q, Quantity::Force});
  }
  return names;
}

void history_row(const RunView& run, const std::vector<HistoryColumn>& columns, std::vector<double>& row) {
  row.clear();
  row.push_back(run.time());
  const Structure& s = run.structure();
  for (const HistoryColumn& c : columns) {
    Vec3 u, v, a, r = Vec3::Zero();
    const int k = s.index_of(c.node);
    if (k >= 0) {
      const StructuralNode& node = s.nodes[static_cast<size_t>(k)];
      u = node.u;
      v = node.v;
      a = node.accel;
      r = node.reaction;
    } else {
      const int i = run.particle_index(c.node);
      const ParticleState& p = run.particles();
      u = p.x[static_cast<size_t>(i)] - run.initial_position(c.node);
      v = p.v[static_cast<size_t>(i)];
      a = p.force[static_cast<size_t>(i)] * p.inv_mass[static_cast<size_t>(i)];
    }
    for (const Vec3* q : {&u, &v, &a})
      for (int d = 0; d < 3; ++d) row.push_back((*q)[d]);
    if (c.carries_cavity)
      for (int d = 0; d < 3; ++d) row.push_back(r[d]);
  }
}

void frame_order(const ParticleState& p, std::vector<size_t>& order) {
  order.resize(p.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p.node_id[a] < p.node_id[b]; });
}

const std::vector<ColumnName>& energy_column_names() {
  static const std::vector<ColumnName> names = [] {
    std::vector<ColumnName> n{{"t", Quantity::Time}};
    for (const char* c : {"ke_particles", "ke_structure", "pe_springs", "pe_contact", "pe_body", "w_external",
                          "e_dashpot", "e_pp_normal", "e_pp_friction", "e_pw_normal", "e_pw_friction", "e_balance"})
      n.push_back({c, Quantity::Energy});
    return n;
  }();
  return names;
}

void energy_row(const RunView& run, std::vector<double>& row) {
  const EnergyLedger e = run.energy();
  row = {run.time(),  e.ke_particles, e.ke_structure,  e.pe_springs,  e.pe_contact,    e.pe_body,  e.w_external,
         e.e_dashpot, e.e_pp_normal,  e.e_pp_friction, e.e_pw_normal, e.e_pw_friction, e.balance()};
}

}  // namespace pdamp
