#include "solver/cavity_slabs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "contact/cell_grid.h"
#include "core/error.h"
#include "core/field_list.h"

namespace pdamp {
namespace {

template <class T>
void put(std::vector<unsigned char>& bytes, const T& value) {
  const auto* b = reinterpret_cast<const unsigned char*>(&value);
  bytes.insert(bytes.end(), b, b + sizeof(T));
}

void put(std::vector<unsigned char>& bytes, const Vec3& v) {
  for (int d = 0; d < 3; ++d) put(bytes, v[d]);
}

/// Reads a message another rank wrote with put(); a message that ends early is a RunError.
struct Message {
  const std::vector<unsigned char>& bytes;
  size_t at = 0;

  template <class T>
  T take() {
    if (sizeof(T) > bytes.size() - at) throw RunError("a message between ranks ended early");
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
  }
  Vec3 take_vec() {
    Vec3 v;
    for (int d = 0; d < 3; ++d) v[d] = take<double>();
    return v;
  }
  /// One particle as pack_entry wrote it, appended to `p`.
  void take_particle(ParticleState& p) {
    if (particle_bytes() > bytes.size() - at) throw RunError("a message between ranks ended early");
    unpack_entry(p, bytes, at);
  }
  void finish() const {
    if (at != bytes.size()) throw RunError("a message between ranks is longer than it says");
  }
  static size_t particle_bytes() {
    static const size_t size = [] {
      ParticleState one;
      one.resize(1);
      std::vector<unsigned char> b;
      pack_entry(one, 0, b);
      return b.size();
    }();
    return size;
  }
};

/// A split cavity's grid and slabs, the same on every rank.
struct SlabGrid {
  CellGrid grid;
  long long count = 0;
  std::vector<long long> before;  ///< the particles in layers below z, for z = 0 .. nz
  std::vector<long long> first;   ///< the first layer of each rank's slab, and nz

  int owner_of_layer(long long z) const {
    return static_cast<int>(std::upper_bound(first.begin(), first.end(), z) - first.begin()) - 1;
  }
  /// Slabs of whole layers, each rank's starting at the layer boundary nearest to where the work
  /// below (`layer_work`: particles plus their list entries) reaches its share. Returns the
  /// heaviest slab's work over the mean.
  double cut(const long long* layer_count, const long long* layer_work, int ranks) {
    const long long nz = grid.nz;
    std::vector<long long> done(static_cast<size_t>(nz) + 1, 0);
    before.assign(static_cast<size_t>(nz) + 1, 0);
    for (long long z = 0; z < nz; ++z) {
      before[static_cast<size_t>(z) + 1] = before[static_cast<size_t>(z)] + layer_count[z];
      done[static_cast<size_t>(z) + 1] = done[static_cast<size_t>(z)] + layer_work[z];
    }
    const long long total = done.back();
    first.assign(static_cast<size_t>(ranks) + 1, nz);
    first[0] = 0;
    for (int r = 1; r < ranks; ++r) {
      const long long share = total * r / ranks;
      long long z = std::lower_bound(done.begin(), done.end(), share) - done.begin();
      if (z > 0 && share - done[static_cast<size_t>(z) - 1] < done[static_cast<size_t>(z)] - share) --z;
      first[static_cast<size_t>(r)] = std::clamp(z, first[static_cast<size_t>(r) - 1], nz);
    }
    long long heaviest = 0;
    for (size_t r = 0; r < static_cast<size_t>(ranks); ++r)
      heaviest = std::max(heaviest, done[static_cast<size_t>(first[r + 1])] - done[static_cast<size_t>(first[r])]);
    return total > 0 ? static_cast<double>(heaviest) * ranks / static_cast<double>(total) : 1.0;
  }
};

}  // namespace

void SlabPlacement::own_all(size_t n, int rank) {
  holder.assign(n, rank);
  key.assign(n, -1);
  ghost.assign(n, 0);
}

CavitySlabs::CavitySlabs(const RankShare& share) {
  if (!share.link || !share.splits_any()) return;
  link_ = share.link;
  rank_ = share.rank;
  ranks_ = share.link->ranks();
  slot_of_cavity_.assign(share.cavity_owner.size(), -1);
  for (size_t c = 0; c < share.cavity_owner.size(); ++c)
    if (share.splits(static_cast<int>(c))) slot_of_cavity_[c] = static_cast<int>(split_count_++);
}

void CavitySlabs::deal(ParticleState& p, SlabPlacement& at, NeighbourLists& lists, ContactStore& store, double cell) {
  const size_t n = p.size(), ranks = static_cast<size_t>(ranks_);
  auto split_slot = [&](size_t k) { return slot_of_cavity_[static_cast<size_t>(p.cavity[k])]; };
  auto own_split = [&](size_t k) { return split_slot(k) >= 0 && !at.ghost[k]; };

  // Each split cavity's grid, planned from every rank's own particles as the serial run plans it.
  std::vector<double> box(6 * split_count_, -INFINITY);
  std::vector<long long> counts(split_count_, 0);
  for (size_t k = 0; k < n; ++k) {
    if (!own_split(k)) continue;
    const size_t s = static_cast<size_t>(split_slot(k));
    for (int d = 0; d < 3; ++d) {
      box[6 * s + static_cast<size_t>(d)] = std::max(box[6 * s + static_cast<size_t>(d)], -p.x[k][d]);
      box[6 * s + 3 + static_cast<size_t>(d)] = std::max(box[6 * s + 3 + static_cast<size_t>(d)], p.x[k][d]);
    }
    ++counts[s];
  }
  box = link_->max_each(box);
  counts = link_->sum_each(counts);
  std::vector<SlabGrid> slabs(split_count_);
  std::vector<size_t> layer_at(split_count_ + 1, 0);
  for (size_t s = 0; s < split_count_; ++s) {
    SlabGrid& g = slabs[s];
    g.count = counts[s];
    if (g.count > 0)
      g.grid.plan(Vec3(-box[6 * s], -box[6 * s + 1], -box[6 * s + 2]),
                  Vec3(box[6 * s + 3], box[6 * s + 4], box[6 * s + 5]), static_cast<size_t>(g.count), cell);
    layer_at[s + 1] = layer_at[s] + static_cast<size_t>(g.grid.nz);
  }
  // The particles in each layer and their work (each one plus its list entries: a settled layer
  // with its floor costs more than a loose one), over every rank: the slabs' cuts.
  std::vector<long long> work(n, 1);
  for (const PairEntry& e : lists.pairs) {
    ++work[static_cast<size_t>(e.i)];
    ++work[static_cast<size_t>(e.j)];
  }
  for (const WallEntry& e : lists.walls) ++work[static_cast<size_t>(e.i)];
  const size_t all_layers = layer_at.back();
  std::vector<long long> layers(2 * all_layers, 0);  // the counts, then the work
  for (size_t k = 0; k < n; ++k)
    if (own_split(k)) {
      const size_t s = static_cast<size_t>(split_slot(k));
      const size_t z = layer_at[s] + static_cast<size_t>(slabs[s].grid.layer_of(p.x[k]));
      ++layers[z];
      layers[all_layers + z] += work[k];
    }
  layers = link_->sum_each(layers);
  last_imbalance_ = 1.0;
  for (size_t s = 0; s < split_count_; ++s)
    last_imbalance_ = std::max(
        last_imbalance_, slabs[s].cut(layers.data() + layer_at[s], layers.data() + all_layers + layer_at[s], ranks_));
  worst_imbalance_ = std::max(worst_imbalance_, last_imbalance_);

  // Who owns each particle of a split cavity next, own and ghost alike (a contact's history goes to
  // both its particles' new owners).
  std::vector<int> next(n, -1);
  for (size_t k = 0; k < n; ++k)
    if (split_slot(k) >= 0) {
      const SlabGrid& g = slabs[static_cast<size_t>(split_slot(k))];
      next[k] = g.owner_of_layer(g.grid.layer_of(p.x[k]));
    }
  // To each new owner: its particles (with their last key and their cell), then the histories of
  // the contacts whose i this rank owns, to both sides' owners.
  struct Outbox {
    std::vector<unsigned char> particles, pairs, walls;
    long long particle_count = 0, pair_count = 0, wall_count = 0;
  };
  std::vector<Outbox> out(ranks);
  const size_t stride = static_cast<size_t>(store.stride());
  auto put_history = [&](std::vector<unsigned char>& bytes, int slot) {
    const double* h = store.slot(slot);
    for (size_t q = 0; q < stride; ++q) put(bytes, h[q]);
  };
  for (size_t k = 0; k < n; ++k) {
    if (!own_split(k) || next[k] == rank_) continue;  // a particle that stays is not copied
    Outbox& o = out[static_cast<size_t>(next[k])];
    pack_entry(p, k, o.particles);
    put(o.particles, at.key[k]);
    put(o.particles, slabs[static_cast<size_t>(split_slot(k))].grid.cell_of(p.x[k]));
    ++o.particle_count;
  }
  for (const PairEntry& e : lists.pairs) {
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    if (e.slot < 0 || !own_split(i)) continue;
    for (const int to : {next[i], next[j]}) {
      Outbox& o = out[static_cast<size_t>(to)];
      put(o.pairs, e.i_node);
      put(o.pairs, e.j_node);
      put_history(o.pairs, e.slot);
      ++o.pair_count;
      if (next[i] == next[j]) break;  // one owner for both
    }
  }
  for (const WallEntry& e : lists.walls) {
    const size_t i = static_cast<size_t>(e.i);
    if (e.slot < 0 || !own_split(i)) continue;
    Outbox& o = out[static_cast<size_t>(next[i])];
    put(o.walls, e.i_node);
    put(o.walls, e.wall);
    put_history(o.walls, e.slot);
    ++o.wall_count;
  }
  RankMessages messages(ranks);
  for (size_t r = 0; r < ranks; ++r) {
    std::vector<unsigned char>& m = messages[r];
    put(m, out[r].particle_count);
    m.insert(m.end(), out[r].particles.begin(), out[r].particles.end());
    put(m, out[r].pair_count);
    m.insert(m.end(), out[r].pairs.begin(), out[r].pairs.end());
    put(m, out[r].wall_count);
    m.insert(m.end(), out[r].walls.begin(), out[r].walls.end());
  }
  const RankMessages in = link_->exchange(messages);

  // The whole cavities' particles and list entries stay, and the own particles that stay in this
  // slab; the ghosts go; the split cavities' entries are those that came in.
  std::vector<size_t> kept;
  std::vector<std::pair<long long, long long>> cell_and_key;  // of each particle kept, then come in
  for (size_t k = 0; k < n; ++k) {
    if (split_slot(k) < 0) {
      kept.push_back(k);
      cell_and_key.emplace_back(-1, -1);
    } else if (own_split(k) && next[k] == rank_) {
      kept.push_back(k);
      cell_and_key.emplace_back(slabs[static_cast<size_t>(split_slot(k))].grid.cell_of(p.x[k]), at.key[k]);
    }
  }
  auto whole_pair = [&](const PairEntry& e) { return split_slot(static_cast<size_t>(e.i)) < 0; };
  auto whole_wall = [&](const WallEntry& e) { return split_slot(static_cast<size_t>(e.i)) < 0; };
  lists.pairs.erase(std::stable_partition(lists.pairs.begin(), lists.pairs.end(), whole_pair), lists.pairs.end());
  lists.walls.erase(std::stable_partition(lists.walls.begin(), lists.walls.end(), whole_wall), lists.walls.end());
  p.reorder(kept);
  p.resize(kept.size());
  at.own_all(kept.size(), rank_);
  auto take_history = [&](Message& m) {
    const int slot = store.allocate();
    double* h = store.slot(slot);
    for (size_t q = 0; q < stride; ++q) h[q] = m.take<double>();
    return slot;
  };
  for (size_t r = 0; r < ranks; ++r) {
    Message m{in[r]};
    for (long long c = m.take<long long>(); c > 0; --c) {
      m.take_particle(p);
      const long long key = m.take<long long>();
      cell_and_key.emplace_back(m.take<long long>(), key);
    }
    for (long long c = m.take<long long>(); c > 0; --c) {
      const int i_node = m.take<int>(), j_node = m.take<int>();
      lists.pairs.push_back({0, 0, take_history(m), i_node, j_node});
    }
    for (long long c = m.take<long long>(); c > 0; --c) {
      const int node = m.take<int>(), wall = m.take<int>();
      lists.walls.push_back({0, wall, take_history(m), node});
    }
    m.finish();
  }
  // The slabs' particles numbered: by cell, then by their last order, after the particles of the
  // layers below.
  std::vector<size_t> slab;
  for (size_t k = 0; k < p.size(); ++k)
    if (split_slot(k) >= 0) slab.push_back(k);
  std::sort(slab.begin(), slab.end(), [&](size_t a, size_t b) { return cell_and_key[a] < cell_and_key[b]; });
  at.holder.resize(p.size(), rank_);
  at.ghost.resize(p.size(), 0);
  at.key.resize(p.size(), -1);
  std::vector<long long> next_key(split_count_);
  for (size_t s = 0; s < split_count_; ++s)
    next_key[s] = slabs[s].before[static_cast<size_t>(slabs[s].first[static_cast<size_t>(rank_)])];
  for (size_t k : slab) at.key[k] = next_key[static_cast<size_t>(split_slot(k))]++;

  // The ghosts: this slab's bottom and top layers to the slabs below and above.
  RankMessages ghosts_out(ranks);
  std::vector<long long> ghost_count(ranks, 0);
  std::vector<std::vector<unsigned char>> ghost_bytes(ranks);
  for (size_t k : slab) {
    const SlabGrid& g = slabs[static_cast<size_t>(split_slot(k))];
    const long long z = g.grid.layer_of(p.x[k]);
    const long long bottom = g.first[static_cast<size_t>(rank_)], top = g.first[static_cast<size_t>(rank_) + 1] - 1;
    for (const long long beside : {z == bottom ? bottom - 1 : -1, z == top ? top + 1 : -1}) {
      if (beside < 0 || beside >= g.grid.nz) continue;
      const size_t to = static_cast<size_t>(g.owner_of_layer(beside));
      pack_entry(p, k, ghost_bytes[to]);
      put(ghost_bytes[to], at.key[k]);
      ++ghost_count[to];
    }
  }
  for (size_t r = 0; r < ranks; ++r) {
    put(ghosts_out[r], ghost_count[r]);
    ghosts_out[r].insert(ghosts_out[r].end(), ghost_bytes[r].begin(), ghost_bytes[r].end());
  }
  const RankMessages ghosts_in = link_->exchange(ghosts_out);
  for (size_t r = 0; r < ranks; ++r) {
    Message m{ghosts_in[r]};
    for (long long c = m.take<long long>(); c > 0; --c) {
      m.take_particle(p);
      at.holder.push_back(static_cast<int>(r));
      at.key.push_back(m.take<long long>());
      at.ghost.push_back(1);
    }
    m.finish();
  }
}

void CavitySlabs::plan_refresh(const ParticleState& p, const SlabPlacement& at, const NeighbourLists& lists) {
  send_.assign(static_cast<size_t>(ranks_), {});
  receive_.assign(static_cast<size_t>(ranks_), {});
  if (at.size() != p.size()) throw RunError("the ranks' particle placement does not match the particles");
  for (const PairEntry& e : lists.pairs) {
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    if (at.ghost[i] == at.ghost[j]) continue;
    const size_t own = at.ghost[i] ? j : i, ghost = at.ghost[i] ? i : j;
    const size_t r = static_cast<size_t>(at.holder[ghost]);
    send_[r].push_back(static_cast<int>(own));
    receive_[r].push_back(static_cast<int>(ghost));
  }
  // In index order, which is the split cavity's order on both sides: the owner sends what the
  // other expects, in the order it expects it.
  for (auto* lists_of : {&send_, &receive_})
    for (std::vector<int>& list : *lists_of) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
}

void CavitySlabs::refresh(ParticleState& p) {
  const size_t ranks = static_cast<size_t>(ranks_);
  RankMessages out(ranks);
  for (size_t r = 0; r < ranks; ++r)
    for (int k : send_[r]) {
      put(out[r], p.x[static_cast<size_t>(k)]);
      put(out[r], p.v[static_cast<size_t>(k)]);
      put(out[r], p.omega[static_cast<size_t>(k)]);
    }
  std::vector<size_t> expected(ranks);
  for (size_t r = 0; r < ranks; ++r) expected[r] = receive_[r].size() * 9 * sizeof(double);
  const RankMessages in = link_->exchange_known(out, expected);
  for (size_t r = 0; r < ranks; ++r) {
    if (in[r].size() != receive_[r].size() * 9 * sizeof(double))
      throw RunError("rank " + std::to_string(r) + " sent " + std::to_string(in[r].size()) + " bytes of ghosts where " +
                     std::to_string(receive_[r].size()) + " ghosts were expected");
    Message m{in[r]};
    for (int k : receive_[r]) {
      p.x[static_cast<size_t>(k)] = m.take_vec();
      p.v[static_cast<size_t>(k)] = m.take_vec();
      p.omega[static_cast<size_t>(k)] = m.take_vec();
    }
  }
}

void CavitySlabs::share_reactions(const std::vector<WallReaction>& mine, std::vector<Vec3>& cavity_force) {
  std::vector<unsigned char> bytes;
  bytes.reserve(mine.size() * (sizeof(int) + 3 * sizeof(double)));
  for (const WallReaction& w : mine) {
    put(bytes, w.cavity);
    put(bytes, w.force);
  }
  const RankMessages all = link_->all_gather(bytes);
  for (Vec3& f : cavity_force) f.setZero();
  for (const std::vector<unsigned char>& from : all) {
    Message m{from};
    while (m.at < from.size()) {
      const int cavity = m.take<int>();
      const Vec3 force = m.take_vec();
      if (cavity < 0 || static_cast<size_t>(cavity) >= cavity_force.size())
        throw RunError("a rank sent a wall force on cavity index " + std::to_string(cavity) + ", which does not exist");
      cavity_force[static_cast<size_t>(cavity)] -= force;
    }
  }
}

size_t CavitySlabs::ghosts() const {
  size_t n = 0;
  for (const std::vector<int>& list : receive_) n += list.size();
  return n;
}

size_t CavitySlabs::sent_per_step() const {
  size_t n = 0;
  for (const std::vector<int>& list : send_) n += list.size();
  return n;
}

}  // namespace pdamp
