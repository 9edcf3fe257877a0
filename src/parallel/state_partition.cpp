#include "parallel/state_partition.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>
#include <unordered_map>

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

SolverState part_of_state(const SolverState& whole, const std::vector<int>& owner, int rank, int ranks,
                          SlabPlacement* placement, const std::vector<int>& node_owner) {
  SolverState s = replicated(whole);
  const ParticleState& p = whole.particles;
  // Each particle's place in its cavity, and its owner: a split cavity's particles are cut into
  // runs of equal count, rank after rank, in the whole cavity's order (any cut keeps the serial
  // order; the next list build cuts by slab).
  std::vector<long long> in_cavity(p.size()), count(owner.size(), 0);
  for (size_t k = 0; k < p.size(); ++k) {
    const size_t cavity = static_cast<size_t>(p.cavity[k]);
    if (p.cavity[k] < 0 || cavity >= owner.size())
      throw RunError("restart: a particle names a cavity that does not exist");
    in_cavity[k] = count[cavity]++;
  }
  const long long n_ranks = std::max(ranks, 1);
  auto holder_of = [&](size_t k) {
    const size_t cavity = static_cast<size_t>(p.cavity[k]);
    if (owner[cavity] != kSplitCavity) return owner[cavity];
    int r = static_cast<int>(in_cavity[k] * n_ranks / count[cavity]);
    while (r + 1 < n_ranks && count[cavity] * (r + 1) / n_ranks <= in_cavity[k]) ++r;
    while (r > 0 && count[cavity] * r / n_ranks > in_cavity[k]) --r;
    return r;
  };
  std::vector<int> holder(p.size());
  std::vector<char> own(p.size()), needed(p.size());
  for (size_t k = 0; k < p.size(); ++k) {
    holder[k] = holder_of(k);
    own[k] = needed[k] = holder[k] == rank;
  }
  auto valid = [&](int k) { return k >= 0 && static_cast<size_t>(k) < p.size(); };
  for (const PairEntry& e : whole.lists.pairs) {
    if (!valid(e.i) || !valid(e.j)) throw RunError("restart: a neighbour pair names a particle that does not exist");
    if (p.cavity[static_cast<size_t>(e.i)] != p.cavity[static_cast<size_t>(e.j)])
      throw RunError("restart: a neighbour pair joins particles of different cavities");
    // A pair across ranks: the other side is a ghost here.
    if (own[static_cast<size_t>(e.i)] || own[static_cast<size_t>(e.j)])
      needed[static_cast<size_t>(e.i)] = needed[static_cast<size_t>(e.j)] = 1;
  }
  std::vector<int> local(p.size(), -1);
  std::vector<size_t> kept;
  for (size_t k = 0; k < p.size(); ++k)
    if (needed[k]) {
      local[k] = static_cast<int>(kept.size());
      kept.push_back(k);
    }
  s.particles = p;
  s.particles.reorder(kept);
  s.particles.resize(kept.size());
  if (placement) {
    placement->own_all(kept.size(), rank);
    for (size_t q = 0; q < kept.size(); ++q) {
      const size_t k = kept[q];
      placement->holder[q] = holder[k];
      placement->ghost[q] = own[k] ? 0 : 1;
      if (owner[static_cast<size_t>(p.cavity[k])] == kSplitCavity) placement->key[q] = in_cavity[k];
    }
  } else {
    for (size_t k : kept)
      if (!own[k]) throw RunError("restart: a split cavity's part needs a placement for its ghosts");
  }
  std::vector<PairEntry> pairs;
  std::vector<WallEntry> walls;
  for (PairEntry e : whole.lists.pairs) {
    if (!own[static_cast<size_t>(e.i)] && !own[static_cast<size_t>(e.j)]) continue;
    e.i = local[static_cast<size_t>(e.i)];
    e.j = local[static_cast<size_t>(e.j)];
    pairs.push_back(e);
  }
  for (WallEntry e : whole.lists.walls) {
    if (!valid(e.i)) throw RunError("restart: a wall contact names a particle that does not exist");
    if (!own[static_cast<size_t>(e.i)]) continue;
    e.i = local[static_cast<size_t>(e.i)];
    walls.push_back(e);
  }
  const std::vector<const ContactStoreState*> pair_stores(pairs.size(), &whole.store),
      wall_stores(walls.size(), &whole.store);
  pack_lists(std::move(pairs), std::move(walls), pair_stores, wall_stores, s);
  if (rank == 0) {
    s.work = whole.work;
    s.particle_external = whole.particle_external;
  } else if (!node_owner.empty()) {
    s.structure.dashpot = s.structure.external = 0.0;
  }
  return s;
}

SolverState whole_state(const std::vector<SolverState>& parts, const std::vector<int>& node_owner) {
  if (parts.empty()) return {};
  SolverState s = replicated(parts[0]);
  if (!node_owner.empty()) {
    // Each node from the rank that computes it; the work of loads and dashpots summed.
    StructureState& t = s.structure;
    for (size_t k = 0; k < node_owner.size(); ++k) {
      const size_t r = static_cast<size_t>(node_owner[k]);
      if (r >= parts.size() || k >= t.u.size())
        throw RunError("a structural node names rank " + std::to_string(r) + " of " + std::to_string(parts.size()));
      const StructureState& from = parts[r].structure;
      StructureState::fields(t, [&](const char* name, auto& field) {
        using Field = std::decay_t<decltype(field)>;
        if constexpr (is_vector<Field>::value) {
          StructureState::fields(from, [&](const char* from_name, const auto& from_field) {
            using From = std::decay_t<decltype(from_field)>;
            if constexpr (std::is_same_v<From, Field>)
              if (std::strcmp(name, from_name) == 0) field.at(k) = from_field.at(k);
          });
        }
      });
    }
    t.dashpot = t.external = 0.0;
    for (const SolverState& part : parts) {
      t.dashpot += part.structure.dashpot;
      t.external += part.structure.external;
    }
  }
  const size_t cavities = parts[0].cavities.offset.size();
  // The new index of each part's particles: cavity after cavity, each from the part that has it.
  std::vector<std::vector<std::vector<size_t>>> members(parts.size(), std::vector<std::vector<size_t>>(cavities));
  for (size_t r = 0; r < parts.size(); ++r) {
    const ParticleState& p = parts[r].particles;
    for (size_t k = 0; k < p.size(); ++k) {
      const size_t c = static_cast<size_t>(p.cavity[k]);
      if (c >= cavities) throw RunError("a rank's particle names a cavity that does not exist");
      members[r][c].push_back(k);
    }
  }
  std::vector<std::pair<size_t, size_t>> source;  // (part, local index) of each whole-state particle
  for (size_t c = 0; c < cavities; ++c)
    for (size_t r = 0; r < parts.size(); ++r)
      for (size_t k : members[r][c]) source.emplace_back(r, k);
  s.particles.resize(0);
  for (const auto& [r, k] : source) append_entry(parts[r].particles, k, s.particles);
  // Entries by node id: a part of a split cavity lists pairs whose j another part holds.
  std::unordered_map<int, int> global_of_node;
  for (size_t k = 0; k < s.particles.size(); ++k)
    if (!global_of_node.emplace(s.particles.node_id[k], static_cast<int>(k)).second)
      throw RunError("two ranks hold particle " + std::to_string(s.particles.node_id[k]));
  auto global = [&](int node) {
    const auto it = global_of_node.find(node);
    if (it == global_of_node.end())
      throw RunError("a rank lists a contact of particle " + std::to_string(node) + ", which no rank holds");
    return it->second;
  };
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
      e.i = global(e.i_node);
      e.j = global(e.j_node);
      pairs.push_back({e, &parts[r].store});
    }
    for (WallEntry e : parts[r].lists.walls) {
      e.i = global(e.i_node);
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
