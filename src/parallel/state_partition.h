#pragma once
// A run's whole state (solver/solver_state.h) and its parts on the ranks that hold the cavities,
// and back: a restart file always holds the whole state in the serial run's particle order, so that
// a run written under P ranks continues under any other count, or serially.
#include <vector>

#include "solver/cavity_slabs.h"
#include "solver/solver_state.h"

namespace pdamp {

/// The part of `whole` that rank `rank` of `ranks` holds: the particles of its cavities (`owner`:
/// the rank of each cavity, or kSplitCavity) in their order, and of each split cavity a run of
/// its particles (runs of equal count, rank after rank, in the cavity's order) with the ghosts its
/// pairs need; the list entries of those particles with their histories, and every replicated
/// value (structure, cavities, time). `placement` gets where each particle sits (it must be given
/// when a cavity is split). The work totals and the particles' external work are sums over
/// particles: rank 0 carries them, the others start from zero; so it carries the structure's
/// work of loads and dashpots when the structure is split (`node_owner`: the rank computing each
/// node, RankShare::node_owner; empty: every rank computes every node).
SolverState part_of_state(const SolverState& whole, const std::vector<int>& owner, int rank, int ranks = 1,
                          SlabPlacement* placement = nullptr, const std::vector<int>& node_owner = {});

/// The whole state from every rank's part (its own particles, ExplicitSolver::save_state), in rank
/// order: the particles cavity after cavity (as the serial run orders them), each cavity's in its
/// ranks' order; the lists remapped by node id and sorted as
/// a serial build sorts them; the histories packed in list order; the sums added in rank order.
/// The replicated values are rank 0's; with the structure split (`node_owner` not empty) each
/// node's fields are its rank's and the structure's work sums are added in rank order.
SolverState whole_state(const std::vector<SolverState>& parts, const std::vector<int>& node_owner = {});

}  // namespace pdamp
