#include "contact/neighbour_lists.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "contact/cell_grid.h"

namespace pdamp {

std::uint64_t NeighbourLists::pair_key(int node_a, int node_b) {
  const auto lo = static_cast<std::uint64_t>(std::min(node_a, node_b));
  const auto hi = static_cast<std::uint64_t>(std::max(node_a, node_b));
  return (lo << 32) | hi;
}

std::uint64_t NeighbourLists::wall_key(int node, int wall) {
  return (static_cast<std::uint64_t>(node) << 32) | (0x80000000ULL + static_cast<std::uint64_t>(wall));
}

void NeighbourLists::build(ParticleState& p, const std::vector<WallPrimitive>& wall_primitives,
                           const std::vector<Vec3>& cavity_offset, double skin, ContactStore& store,
                           const std::vector<std::uint8_t>* ghost) {
  auto is_ghost = [ghost](size_t k) { return ghost && (*ghost)[k] != 0; };
  // Remember where every active contact's history is, by node ids.
  std::unordered_map<std::uint64_t, int> carried;
  for (const PairEntry& e : pairs)
    if (e.slot >= 0) carried.emplace(pair_key(e.i_node, e.j_node), e.slot);
  for (const WallEntry& e : walls)
    if (e.slot >= 0) carried.emplace(wall_key(e.i_node, e.wall), e.slot);
  auto take = [&](std::uint64_t key) {
    const auto it = carried.find(key);
    if (it == carried.end()) return -1;
    const int slot = it->second;
    carried.erase(it);
    return slot;
  };

  const size_t n = p.size();
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  CellGrid grid;
  pairs.clear();
  if (n > 0) grid.build(p.x, 2.0 * r_max + skin);
  for (size_t k = 0; k < n; ++k) {
    const Vec3& xi = p.x[k];
    const long long cx = grid.coord(xi.x(), grid.origin.x(), grid.nx);
    const long long cy = grid.coord(xi.y(), grid.origin.y(), grid.ny);
    const long long cz = grid.coord(xi.z(), grid.origin.z(), grid.nz);
    for (long long dz = -1; dz <= 1; ++dz)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dx = -1; dx <= 1; ++dx) {
          const long long x = cx + dx, y = cy + dy, z = cz + dz;
          if (x < 0 || y < 0 || z < 0 || x >= grid.nx || y >= grid.ny || z >= grid.nz) continue;
          const size_t c = static_cast<size_t>(x + grid.nx * (y + grid.ny * z));
          for (int q = grid.start[c]; q < grid.start[c + 1]; ++q) {
            const int j = grid.index[static_cast<size_t>(q)];
            if (static_cast<size_t>(j) <= k || p.cavity[static_cast<size_t>(j)] != p.cavity[k]) continue;
            if (is_ghost(k) && is_ghost(static_cast<size_t>(j))) continue;  // both sides another rank's
            const double reach = p.radius[k] + p.radius[static_cast<size_t>(j)] + skin;
            if ((p.x[static_cast<size_t>(j)] - xi).squaredNorm() < reach * reach) {
              // The side with the smaller node id is always i: the history holds vectors of i
              // relative to j, so the orientation must survive any reordering of the particles.
              int a = static_cast<int>(k), b = j;
              if (p.node_id[static_cast<size_t>(a)] > p.node_id[static_cast<size_t>(b)]) std::swap(a, b);
              pairs.push_back({a, b, -1, p.node_id[static_cast<size_t>(a)], p.node_id[static_cast<size_t>(b)]});
            }
          }
        }
  }
  // The grid visits cells in a fixed order, but sort anyway so the list (and the summation order of
  // forces) depends only on the particle order.
  std::sort(pairs.begin(), pairs.end(),
            [](const PairEntry& a, const PairEntry& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  for (PairEntry& e : pairs) e.slot = take(pair_key(e.i_node, e.j_node));

  walls.clear();
  // Each cavity's walls, in wall order: a particle meets only its own cavity's (thousands of
  // cavities would otherwise cost every particle every wall at every build).
  std::vector<std::vector<size_t>> walls_of;
  for (size_t w = 0; w < wall_primitives.size(); ++w) {
    const size_t c = static_cast<size_t>(wall_primitives[w].cavity);
    if (c >= walls_of.size()) walls_of.resize(c + 1);
    walls_of[c].push_back(w);
  }
  for (size_t k = 0; k < n; ++k)
    if (static_cast<size_t>(p.cavity[k]) >= walls_of.size()) walls_of.resize(static_cast<size_t>(p.cavity[k]) + 1);
  for (size_t k = 0; k < n; ++k) {
    if (is_ghost(k)) continue;  // its owner lists its walls
    for (size_t w : walls_of[static_cast<size_t>(p.cavity[k])]) {
      const WallPrimitive& wall = wall_primitives[w];
      const WallContact c = wall_contact(wall, p.x[k] - cavity_offset[static_cast<size_t>(wall.cavity)], p.radius[k]);
      if (c.overlap > -skin)
        walls.push_back({static_cast<int>(k), static_cast<int>(w), take(wall_key(p.node_id[k], static_cast<int>(w))),
                         p.node_id[k]});
    }
  }
  // Contacts that are no longer candidates cannot be touching: compacting keeps only the listed
  // ones' histories, so theirs are gone.
  compact_histories(store);

  for (size_t k = 0; k < n; ++k) p.x_at_build[k] = p.x[k];
  offset_at_build_ = cavity_offset;
  ++builds_;
}

void NeighbourLists::compact_histories(ContactStore& store) {
  std::vector<int> order;
  for (const PairEntry& e : pairs)
    if (e.slot >= 0) order.push_back(e.slot);
  for (const WallEntry& e : walls)
    if (e.slot >= 0) order.push_back(e.slot);
  store.compact(order);
  int next = 0;
  for (PairEntry& e : pairs)
    if (e.slot >= 0) e.slot = next++;
  for (WallEntry& e : walls)
    if (e.slot >= 0) e.slot = next++;
}

bool NeighbourLists::needs_rebuild(const std::vector<Vec3>& cavity_offset, double skin, double particle_move) const {
  if (2.0 * particle_move > skin) return true;
  double wall_move = 0.0;
  for (size_t c = 0; c < cavity_offset.size(); ++c)
    wall_move = std::max(wall_move, (cavity_offset[c] - offset_at_build_[c]).norm());
  return particle_move + wall_move > skin;
}

std::vector<size_t> spatial_order(const ParticleState& p, double cell, const std::vector<long long>* key) {
  // Cavity by cavity, each on a grid of its own: a cavity's particles then come in the same
  // relative order whichever other cavities are present (solver/rank_link.h).
  std::vector<std::vector<size_t>> by_cavity;
  for (size_t k = 0; k < p.size(); ++k) {
    const size_t c = static_cast<size_t>(p.cavity[k]);
    if (c >= by_cavity.size()) by_cavity.resize(c + 1);
    by_cavity[c].push_back(k);
  }
  std::vector<size_t> order;
  order.reserve(p.size());
  std::vector<Vec3> x;
  for (const std::vector<size_t>& members : by_cavity) {
    if (members.empty()) continue;
    if (key && (*key)[members[0]] >= 0) {  // a piece of a split cavity: its place in the whole
      std::vector<size_t> sorted = members;
      std::sort(sorted.begin(), sorted.end(), [key](size_t a, size_t b) { return (*key)[a] < (*key)[b]; });
      order.insert(order.end(), sorted.begin(), sorted.end());
      continue;
    }
    x.clear();
    for (size_t k : members) x.push_back(p.x[k]);
    CellGrid grid;
    grid.build(x, cell);
    for (int local : grid.index) order.push_back(members[static_cast<size_t>(local)]);
  }
  return order;
}

}  // namespace pdamp
