#pragma once
// A cavity too big for one rank, split in space over every rank (RankShare::splits). Each rank owns
// a slab of the whole cavity's cell grid (contact/cell_grid.h): whole layers of constant z, cut
// anew at every list build so that every rank has about the same work (particles plus their list
// entries). It keeps copies (ghosts) of the particles of the next layers that are listed with its
// own. Why slabs, and how they compare with METIS on the cell graph: docs/scaling.md.
//
// The serial run's bits, because a slab of layers is a run of the serial particle order (by cell):
//  - every rank files its particles in the cells of the grid the serial run would plan (from the
//    whole cavity's box and count) and numbers them (`key`) as the serial order does, by cell and
//    then by their last order, so each rank's particles keep the serial relative order;
//  - a pair across the cut is computed on both sides, from the same states and the same (copied)
//    history, and each side keeps the force on its own particle: every particle adds its forces in
//    the serial order. The owner of the pair's i books its work and its stored energy;
//  - the cavities' reactions are summed from every wall force in list order, rank after rank: the
//    serial list order, since rank r's slab comes before rank r + 1's.
// Messages: at a list build, the particles that change slab with their contacts' histories, then
// the layers next to each slab; at every step the ghosts' positions and velocities, and the wall
// forces.
#include <cstdint>
#include <vector>

#include "contact/contact_store.h"
#include "contact/force_kernel.h"
#include "contact/neighbour_lists.h"
#include "core/field_list.h"
#include "solver/rank_link.h"
#include "state/particle_state.h"

namespace pdamp {

/// Where each particle a rank holds sits in a run over ranks, by particle index (empty: every
/// particle is this rank's own, as in a serial run).
struct SlabPlacement {
  std::vector<int> holder;          ///< the rank that owns it (this rank for its own)
  std::vector<long long> key;       ///< its place in its split cavity's serial order; -1 in a whole cavity
  std::vector<std::uint8_t> ghost;  ///< 1 where another rank owns it (the contact pass's mask)

  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("holder", s.holder);
    visit("key", s.key);
    visit("ghost", s.ghost);
  }
  size_t size() const { return holder.size(); }
  void reorder(const std::vector<size_t>& order) { permute_fields(*this, order); }
  /// Every particle this rank's own, in a whole cavity.
  void own_all(size_t n, int rank);
};

class CavitySlabs {
 public:
  CavitySlabs() = default;
  /// The cavities `share` splits; inactive when there are none (or no link).
  explicit CavitySlabs(const RankShare& share);
  bool active() const { return link_ != nullptr; }

  /// Collective, at a list build: the split cavities' particles dealt anew among the ranks, each
  /// with the histories of its contacts; `p` then holds the whole cavities' particles as before,
  /// then this rank's new slabs and their ghosts, with their keys in `at`. The old lists keep the
  /// whole cavities' entries and take, for the split ones', an entry per history received (node ids
  /// and slot only): the build that follows carries the histories over by node ids.
  void deal(ParticleState& p, SlabPlacement& at, NeighbourLists& lists, ContactStore& store, double cell);

  /// Which particles go to which rank at each step, from the lists just built (or restored): each
  /// own particle listed with another rank's ghost, to that rank; each ghost, from its owner.
  void plan_refresh(const ParticleState& p, const SlabPlacement& at, const NeighbourLists& lists);
  /// Collective, every step after the drift: the ghosts take their owners' positions and velocities.
  void refresh(ParticleState& p);
  /// Collective: every cavity's reaction, the wall forces of every rank (`mine`, in list order)
  /// subtracted rank after rank: the serial pass's sum.
  void share_reactions(const std::vector<WallReaction>& mine, std::vector<Vec3>& cavity_force);

  /// Ghosts on this rank now and particles it sends each step (for the log and scaling.md).
  size_t ghosts() const;
  size_t sent_per_step() const;
  /// The heaviest slab's particles over the mean, at the last list build and the worst of all
  /// builds so far (whole layers cannot cut a cavity exactly); 1 without split cavities.
  double slab_imbalance() const { return last_imbalance_; }
  double worst_slab_imbalance() const { return worst_imbalance_; }

 private:
  RankLink* link_ = nullptr;
  int rank_ = 0, ranks_ = 1;
  std::vector<int> slot_of_cavity_;  ///< index among the split cavities, or -1 for a whole one
  size_t split_count_ = 0;
  std::vector<std::vector<int>> send_, receive_;  ///< by rank: particle indices, in index order
  double last_imbalance_ = 1.0, worst_imbalance_ = 1.0;
};

}  // namespace pdamp
