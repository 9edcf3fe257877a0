#pragma once
// One run over several ranks (processes): each rank holds whole cavities, their particles and
// their contacts, and a slab of each cavity too big for one rank (solver/cavity_slabs.h). Every
// rank holds the whole structure and drifts and kicks all of it; each computes the forces of its
// own nodes and shares their accelerations, so all step it from the same ones. The
// solver meets the other ranks at fixed points of its step through a RankLink, and nowhere else;
// the link's implementation (MPI) lives above the solver. A serial run has no link.
//
// The particles of one cavity keep the same relative order on any rank layout (each cavity is
// sorted on its own, contact lists follow the particle order), so every particle sums its contact
// forces in the serial run's order and each cavity's reaction is the serial sum: the trajectories
// are the serial run's bits for any rank count. Only the ledger's sums over particles and contacts
// are added rank by rank, in rank order.
#include <string>
#include <vector>

#include "core/vec3.h"

namespace pdamp {

/// The owner of a cavity split over every rank, each holding a slab of it (solver/cavity_slabs.h).
constexpr int kSplitCavity = -1;

/// Bytes for each rank (a message to rank r is entry r), or from each rank.
using RankMessages = std::vector<std::vector<unsigned char>>;

class RankLink {
 public:
  virtual ~RankLink() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  /// Collective: the largest `value` of any rank. When any rank passes a failure, every rank throws
  /// RunError with the message of the lowest rank that failed, so that all stop together.
  virtual double max_or_fail(double value, const std::string* failure) = 0;
  /// Collective, once at the end of every step: as max_or_fail, and the place where the run loop's
  /// own agreement (an output due, a stop signal) travels in the same message.
  virtual void end_step(const std::string* failure) { max_or_fail(0.0, failure); }
  /// Collective: each cavity's force, from the rank that holds it (`owner`), on every rank.
  virtual void share_cavity_forces(std::vector<Vec3>& force, const std::vector<int>& owner) = 0;
  /// Collective: the element-wise sum of every rank's `values`, added in rank order (the same bits
  /// on every rank).
  virtual std::vector<double> sum_in_rank_order(const std::vector<double>& values) = 0;
  /// Collective: every rank's message to every other (entry r of `to`: for rank r, this rank's own
  /// included); returns what each rank sent this one.
  virtual RankMessages exchange(const RankMessages& to) = 0;
  /// As exchange, when each side knows the sizes: `from_bytes[r]` bytes come from rank r. Only the
  /// ranks that send or receive something meet (point to point), not all of them.
  virtual RankMessages exchange_known(const RankMessages& to, const std::vector<size_t>& from_bytes) = 0;
  /// Collective: every rank's bytes, in rank order, on every rank.
  virtual RankMessages all_gather(const std::vector<unsigned char>& mine) = 0;
  /// As all_gather, when every rank knows every rank's size (`sizes[r]` bytes from rank r): one
  /// collective instead of two.
  virtual RankMessages all_gather_known(const std::vector<unsigned char>& mine, const std::vector<size_t>& sizes) = 0;
  /// Collective: the element-wise sum and largest of every rank's values.
  virtual std::vector<long long> sum_each(const std::vector<long long>& values) = 0;
  virtual std::vector<double> max_each(const std::vector<double>& values) = 0;
};

/// Which cavities a rank's solver holds, which structural nodes it computes, and its link to the others.
struct RankShare {
  RankLink* link = nullptr;       ///< null: a serial run, which holds everything
  std::vector<int> cavity_owner;  ///< the rank holding each cavity (model order), or kSplitCavity; empty: all here
  /// The rank that computes each structural node's forces (the structure's node order); empty:
  /// every rank computes every node.
  std::vector<int> node_owner;
  int rank = 0;

  bool holds(int cavity) const {
    return cavity_owner.empty() || cavity_owner[static_cast<size_t>(cavity)] == rank || splits(cavity);
  }
  bool splits(int cavity) const {
    return !cavity_owner.empty() && cavity_owner[static_cast<size_t>(cavity)] == kSplitCavity;
  }
  bool splits_any() const {
    for (int owner : cavity_owner)
      if (owner == kSplitCavity) return true;
    return false;
  }
};

}  // namespace pdamp
