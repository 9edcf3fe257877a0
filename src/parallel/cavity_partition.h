#pragma once
// Which rank holds which cavity, and computes which structural node, in a run over several ranks.
// Particles never leave their cavity and cavities meet only through the structure, so whole
// cavities are the pieces: METIS splits the graph of the cavities (weighted by their work) and the
// structural nodes (weight 1), whose edges are the springs and each cavity's tie to its master
// node, so that cavities close in the structure tend to share a rank. A cavity too heavy to be
// placed whole is split in space over every rank instead (solver/cavity_slabs.h). The nodes' parts
// say which rank computes each node's forces when the structure is big enough to split; every
// rank then shares its nodes' accelerations with all (solver/rank_link.h), whatever links are cut.
#include <map>
#include <string>
#include <vector>

#include "model/model.h"
#include "solver/rank_link.h"

namespace pdamp {

/// A cavity is split in space over every rank when it alone would load a rank past this many times
/// the mean: one cavity on 2 ranks (2x) is split; 16 equal cavities on 20 ranks (1.25x) are not,
/// one per rank; 2 equal cavities on 3 ranks (1.5x) are.
constexpr double kSplitShares = 1.25;

/// The structure is split among the ranks (each computes its nodes' forces and shares their
/// accelerations, one more collective a step) from this many structural nodes on: computing a node
/// costs about 24 ns a step (docs/scaling.md), so below a few hundred nodes the collective's few
/// microseconds cost more than the work it saves.
constexpr size_t kSplitStructureFrom = 500;

struct CavityPartition {
  std::vector<int> owner;  ///< rank of each cavity, in model order, or kSplitCavity
  /// The rank computing each structural node's forces, by node id; empty: every rank computes the
  /// whole structure (fewer than kSplitStructureFrom nodes, or one rank).
  std::map<int, int> node_owner;
  std::vector<double> rank_weight;  ///< the cavities' weights summed per rank
  long long cut_links = 0;          ///< structural links between cavities on different ranks
  std::string method;               ///< how it was made, for the log

  /// The heaviest rank's weight over the mean (1: perfect balance).
  double imbalance() const;
};

/// The cavities' `weight` summed per rank of `ranks` by `owner`; a split cavity's (kSplitCavity)
/// shared equally, since its slabs are balanced at every list build.
std::vector<double> rank_weights(const std::vector<int>& owner, const std::vector<double>& weight, int ranks);

/// Each cavity's work: its particles plus its contact-list entries (pairs and walls), or its
/// particles alone before any list exists (`entries` empty).
std::vector<double> cavity_weights(const Model& model, const std::vector<long long>& entries = {});

/// Splits the cavities among `ranks` ranks (>= 1). The same input gives the same partition
/// (METIS with a fixed seed). A cavity heavier than kSplitShares times a rank's fair share (the
/// total over `ranks`) is split in space over every rank (kSplitCavity); with no more whole
/// cavities than ranks, the q-th goes to rank q.
CavityPartition partition_cavities(const Model& model, int ranks, const std::vector<double>& weight);

}  // namespace pdamp
