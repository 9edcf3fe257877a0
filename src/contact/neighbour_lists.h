#pragma once
// Broad phase: a cell grid turned into Verlet lists with a skin. A pair (or a particle and a wall)
// is listed when its gap is below the skin; the lists hold until something has moved more than
// half the skin. Each entry carries its contact-history slot (-1 while not touching), carried over
// across rebuilds by the pair's node ids.
#include <cstdint>
#include <vector>

#include "contact/contact_store.h"
#include "contact/walls.h"
#include "core/vec3.h"
#include "state/particle_state.h"

namespace pdamp {

struct PairEntry {
  int i = 0, j = 0;            ///< particle indices; node_id[i] < node_id[j], whatever the particle order
  int slot = -1;               ///< history slot, -1 while not touching
  int i_node = 0, j_node = 0;  ///< their node ids, which survive a reorder
};

struct WallEntry {
  int i = 0;     ///< particle index
  int wall = 0;  ///< wall primitive index
  int slot = -1;
  int i_node = 0;
};

/// Neighbour lists with their history slots, the walls' build offsets and the build count.
struct NeighbourListsState {
  std::vector<PairEntry> pairs;
  std::vector<WallEntry> walls;
  std::vector<Vec3> offset_at_build;
  long long builds = 0;

  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("pairs", s.pairs);
    visit("walls", s.walls);
    visit("offset_at_build", s.offset_at_build);
    visit("builds", s.builds);
  }
};

class NeighbourLists {
 public:
  std::vector<PairEntry> pairs;
  std::vector<WallEntry> walls;

  /// Rebuilds both lists for particles whose positions are `p.x` and walls offset by the cavities'
  /// current translations `cavity_offset`; history slots follow their contacts, the rest are freed.
  /// Records p.x as x_at_build and the offsets as the walls' build positions. `ghost` (null: none)
  /// marks particles another rank owns (solver/cavity_slabs.h): they meet only this rank's particles,
  /// and their walls are listed by their owner.
  void build(ParticleState& p, const std::vector<WallPrimitive>& wall_primitives,
             const std::vector<Vec3>& cavity_offset, double skin, ContactStore& store,
             const std::vector<std::uint8_t>* ghost = nullptr);

  /// Whether something moved far enough since the build that a contact could be missed;
  /// `particle_move` is the largest particle displacement since the build.
  bool needs_rebuild(const std::vector<Vec3>& cavity_offset, double skin, double particle_move) const;

  long long builds() const { return builds_; }

  /// Restart support (solver/solver_state.h): the lists, build offsets and build count, and back.
  void save_state(NeighbourListsState& s) const;
  void restore_state(const NeighbourListsState& s);

  /// A key naming a contact independently of particle order.
  static std::uint64_t pair_key(int node_a, int node_b);
  static std::uint64_t wall_key(int node, int wall);

 private:
  /// The histories in list order (a thread's contacts then share no cache line with another's).
  void compact_histories(ContactStore& store);

  std::vector<Vec3> offset_at_build_;
  long long builds_ = 0;
};

/// A spatial order of the particles, cavity after cavity (by index), each cavity's by grid cell
/// (cell size `cell`): sorting the particle arrays this way keeps neighbours close in memory. A
/// cavity whose particles have a `key` (>= 0; null: none has) is a piece of a cavity split over
/// ranks, already filed by the whole cavity's grid: its particles are put in key order.
std::vector<size_t> spatial_order(const ParticleState& p, double cell, const std::vector<long long>* key = nullptr);

}  // namespace pdamp
