#include "parallel/state_partition.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace pdamp {
namespace {

/// The replicated values of `from` (everything but the particles, lists and histories).
SolverState replicated(const SolverState& from) {
  SolverState s;
  s.time = from.time;
  s.steps = from.steps;
  s.dt = from.dt;
  s.initial_stored = from.initial_stored;
  s.energy_scale = from.energy_scale;
  s.reaction = from.reaction;
  s.structure = from.structure;
  s.cavities = from.cavities;
  s.lists.offset_at_build = from.lists.offset_at_build;
  s.lists.builds = from.lists.builds;
  s.store.stride = from.store.stride;
  return s;
}

/// Appends history slot `slot` of `from` to `to` and returns its new number.
int copy_slot(const ContactStoreState& from, int slot, ContactStoreState& to) {
  const size_t stride = static_cast<size_t>(from.stride);
  const size_t at = static_cast<size_t>(slot) * stride;
  if (slot < 0 || at + stride > from.data.size()) throw RunError("restart: a contact names a missing history slot");
  to.data.insert(to.data.end(), from.data.begin() + static_cast<std::ptrdiff_t>(at),
                 from.data.begin() + static_cast<std::ptrdiff_t>(at + stride));
  ++to.active;
  return static_cast<int>(to.active - 1);
}

/// Pairs then walls with their histories, packed in list order.
void pack_lists(std::vector<PairEntry> pairs, std::vector<WallEntry> walls,
                const std::vector<const ContactStoreState*>& store_of_pair,
                const std::vector<const ContactStoreState*>& store_of_wall, SolverState& s) {
  s.store.data.clear();
  s.store.active = 0;
  s.store.free.clear();
  for (size_t q = 0; q < pairs.size(); ++q)
    if (pairs[q].slot >= 0) pairs[q].slot = copy_slot(*store_of_pair[q], pairs[q].slot, s.store);
  for (size_t q = 0; q < walls.size(); ++q)
    if (walls[q].slot >= 0) walls[q].slot = copy_slot(*store_of_wall[q], walls[q].slot, s.store);
  s.lists.pairs = std::move(pairs);
  s.lists.walls = std::move(walls);
}

}  // namespace

SolverState part_of_state(const SolverState& whole, const std::vector<int>& owner, int rank) {
  SolverState s = replicated(whole);
  const ParticleState& p = whole.particles;
  std::vector<int> local(p.size(), -1);
  std::vector<size_t> kept;
  for (size_t k = 0; k < p.size(); ++k) {
    const size_t cavity = static_cast<size_t>(p.cavity[k]);
    if (cavity >= owner.size()) throw RunError("restart: a particle names a cavity that does not exist");
    if (owner[cavity] != rank) continue;
    local[k] = static_cast<int>(kept.size());
    kept.push_back(k);
  }
  s.particles = p;
  s.particles.reorder(kept);
  s.particles.resize(kept.size());
  auto held = [&](int k) { return k >= 0 && static_cast<size_t>(k) < p.size() && local[static_cast<size_t>(k)] >= 0; };
  std::vector<PairEntry> pairs;
  std::vector<WallEntry> walls;
  for (PairEntry e : whole.lists.pairs) {
    if (!held(e.i)) continue;
    if (!held(e.j)) throw RunError("restart: a neighbour pair joins particles of different cavities");
    e.i = local[static_cast<size_t>(e.i)];
    e.j = local[static_cast<size_t>(e.j)];
    pairs.push_back(e);
  }
  for (WallEntry e : whole.lists.walls) {
    if (!held(e.i)) continue;
    e.i = local[static_cast<size_t>(e.i)];
    walls.push_back(e);
  }
  const std::vector<const ContactStoreState*> pair_stores(pairs.size(), &whole.store),
      wall_stores(walls.size(), &whole.store);
  pack_lists(std::move(pairs), std::move(walls), pair_stores, wall_stores, s);
  if (rank == 0) {
    s.work = whole.work;
    s.particle_external = whole.particle_external;
  }
  return s;
}

SolverState whole_state(const std::vector<SolverState>& parts) {
  if (parts.empty()) return {};
  SolverState s = replicated(parts[0]);
  const size_t cavities = parts[0].cavities.offset.size();
  // The new index of each part's particles: cavity after cavity, each from the part that has it.
  std::vector<std::vector<int>> global(parts.size());
  std::vector<std::vector<std::vector<size_t>>> members(parts.size(), std::vector<std::vector<size_t>>(cavities));
  for (size_t r = 0; r < parts.size(); ++r) {
    const ParticleState& p = parts[r].particles;
    global[r].assign(p.size(), -1);
    for (size_t k = 0; k < p.size(); ++k) {
      const size_t c = static_cast<size_t>(p.cavity[k]);
      if (c >= cavities) throw RunError("a rank's particle names a cavity that does not exist");
      members[r][c].push_back(k);
    }
  }
  std::vector<std::pair<size_t, size_t>> source;  // (part, local index) of each whole-state particle
  for (size_t c = 0; c < cavities; ++c)
    for (size_t r = 0; r < parts.size(); ++r)
      for (size_t k : members[r][c]) {
        global[r][k] = static_cast<int>(source.size());
        source.emplace_back(r, k);
      }
  s.particles.resize(0);
  for (const auto& [r, k] : source) append_entry(parts[r].particles, k, s.particles);
  // The entries in a serial build's order (neighbour_lists.cpp): pairs by (i, j), walls by (i, wall).
  struct Pair {
    PairEntry e;
    const ContactStoreState* store;
  };
  struct Wall {
    WallEntry e;
    const ContactStoreState* store;
  };
  std::vector<Pair> pairs;
  std::vector<Wall> walls;
  for (size_t r = 0; r < parts.size(); ++r) {
    for (PairEntry e : parts[r].lists.pairs) {
      e.i = global[r].at(static_cast<size_t>(e.i));
      e.j = global[r].at(static_cast<size_t>(e.j));
      pairs.push_back({e, &parts[r].store});
    }
    for (WallEntry e : parts[r].lists.walls) {
      e.i = global[r].at(static_cast<size_t>(e.i));
      walls.push_back({e, &parts[r].store});
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.e.i != b.e.i ? a.e.i < b.e.i : a.e.j < b.e.j; });
  std::sort(walls.begin(), walls.end(),
            [](const Wall& a, const Wall& b) { return a.e.i != b.e.i ? a.e.i < b.e.i : a.e.wall < b.e.wall; });
  std::vector<PairEntry> pair_entries;
  std::vector<WallEntry> wall_entries;
  std::vector<const ContactStoreState*> pair_stores, wall_stores;
  for (const Pair& x : pairs) {
    pair_entries.push_back(x.e);
    pair_stores.push_back(x.store);
  }
  for (const Wall& x : walls) {
    wall_entries.push_back(x.e);
    wall_stores.push_back(x.store);
  }
  pack_lists(std::move(pair_entries), std::move(wall_entries), pair_stores, wall_stores, s);
  for (const SolverState& part : parts) {
    s.work.pp_normal += part.work.pp_normal;
    s.work.pp_tangential += part.work.pp_tangential;
    s.work.pw_normal += part.work.pw_normal;
    s.work.pw_tangential += part.work.pw_tangential;
    s.particle_external += part.particle_external;
  }
  return s;
}

}  // namespace pdamp
