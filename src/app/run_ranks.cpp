#include "app/run_ranks.h"

#include "parallel/state_bytes.h"
#include "parallel/state_partition.h"

namespace pdamp {

RunRanks::RunRanks(const MpiSession& session, const Model& model)
    : session_(&session), partition_(partition_cavities(model, session.size(), cavity_weights(model))), link_(session) {}

std::pair<bool, int> RunRanks::agree(bool due, int signal) {
  const std::vector<long long> all = session_->max({root() && due ? 1LL : 0LL, signal});
  return {all[0] != 0, static_cast<int>(all[1])};
}

std::unique_ptr<GatheredRun> RunRanks::gather(const ExplicitSolver& solver) {
  const EnergyLedger energy = solver.energy();  // collective
  const auto parts = session_->gather(state_bytes(solver.save_state()));
  if (!root()) return nullptr;
  std::vector<SolverState> states;
  for (const auto& bytes : parts) states.push_back(state_from_bytes(bytes));
  return std::make_unique<GatheredRun>(solver, whole_state(states), energy);
}

}  // namespace pdamp
