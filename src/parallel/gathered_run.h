#pragma once
// What the writers see of a run over several ranks, on rank 0: the whole state gathered from every
// rank (parallel/state_partition.h), in the serial run's particle order, or only the history
// nodes' particles when only history.csv and energy.csv are due; with the replicated structure,
// cavities, clock and timer of rank 0's solver and the ledger summed over all ranks.
#include <unordered_map>

#include "solver/explicit_solver.h"
#include "solver/run_view.h"

namespace pdamp {

class GatheredRun final : public RunView {
 public:
  /// `complete`: `whole` holds every particle, list and history; else only the particles on the
  /// history nodes (what history.csv and energy.csv need), and save_state must not be called.
  GatheredRun(const ExplicitSolver& solver, SolverState whole, const EnergyLedger& energy, bool complete)
      : solver_(&solver), whole_(std::move(whole)), energy_(energy), complete_(complete) {
    for (size_t k = 0; k < whole_.particles.size(); ++k)
      index_of_node_[whole_.particles.node_id[k]] = static_cast<int>(k);
  }

  const Model& model() const override { return solver_->model(); }
  double time() const override { return solver_->time(); }
  long long steps() const override { return solver_->steps(); }
  double dt() const override { return solver_->dt(); }
  const ParticleState& particles() const override { return whole_.particles; }
  const Structure& structure() const override { return solver_->structure(); }
  const std::vector<Vec3>& cavity_force() const override { return solver_->cavity_force(); }
  EnergyLedger energy() const override { return energy_; }
  const PhaseTimer& timer() const override { return solver_->timer(); }
  long long neighbour_builds() const override { return solver_->neighbour_builds(); }
  size_t active_contacts() const override { return static_cast<size_t>(whole_.store.active); }
  size_t listed_pairs() const override { return whole_.lists.pairs.size(); }
  size_t listed_walls() const override { return whole_.lists.walls.size(); }
  SolverState save_state() const override { return whole_; }
  bool complete() const { return complete_; }
  int particle_index(int node_id) const override {
    const auto it = index_of_node_.find(node_id);
    return it == index_of_node_.end() ? -1 : it->second;
  }
  const Vec3& initial_position(int node_id) const override { return solver_->initial_position(node_id); }

 private:
  const ExplicitSolver* solver_;
  SolverState whole_;
  EnergyLedger energy_;
  bool complete_;
  std::unordered_map<int, int> index_of_node_;
};

}  // namespace pdamp
