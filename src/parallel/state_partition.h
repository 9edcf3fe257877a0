#pragma once
// A run's whole state (solver/solver_state.h) and its parts on the ranks that hold the cavities,
// and back: a restart file always holds the whole state in the serial run's particle order, so that
// a run written under P ranks continues under any other count, or serially.
#include <vector>

#include "solver/solver_state.h"

namespace pdamp {

/// The part of `whole` that rank `rank` holds: the particles of its cavities (`owner`: the rank of
/// each cavity) in their order, the list entries of those particles with their histories, and
/// every replicated value (structure, cavities, time). The work totals and the particles' external
/// work are sums over particles: rank 0 carries them, the others start from zero.
SolverState part_of_state(const SolverState& whole, const std::vector<int>& owner, int rank);

/// The whole state from every rank's part, in rank order: the particles cavity after cavity (as
/// the serial run orders them), each cavity's in its rank's order; the lists remapped and sorted as
/// a serial build sorts them; the histories packed in list order; the sums added in rank order.
/// The replicated values are rank 0's.
SolverState whole_state(const std::vector<SolverState>& parts);

}  // namespace pdamp
