// A measurement, not a test (hidden: run `build/tests/unit_tests "[.measure]"`): how many contact
// pairs a split of one cavity cuts, and how even it is, for the slabs pdamp uses (whole layers of
// the cell grid, cut by work; solver/cavity_slabs.h) against METIS k-way on the cavity's cell graph
// (cells weighted by their work, edges by the pairs between them). docs/scaling.md quotes it.
#include <metis.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <map>
#include <set>

#include "contact/cell_grid.h"
#include "deck/deck_reader.h"
#include "solver/explicit_solver.h"
#include "solver/time_step.h"

namespace pdamp {
namespace {

struct Cut {
  long long cut_pairs = 0, ghosts = 0;
  double imbalance = 1.0;
};

/// The pairs across parts, the particles with a partner in another part, the heaviest part's work.
Cut measure(const std::vector<PairEntry>& pairs, const std::vector<long long>& work, const std::vector<int>& part,
            int parts) {
  Cut c;
  std::set<std::pair<int, int>> ghosts;  // (particle, the part that needs it)
  for (const PairEntry& e : pairs) {
    const int a = part[static_cast<size_t>(e.i)], b = part[static_cast<size_t>(e.j)];
    if (a == b) continue;
    ++c.cut_pairs;
    ghosts.insert({e.i, b});
    ghosts.insert({e.j, a});
  }
  c.ghosts = static_cast<long long>(ghosts.size());
  std::vector<long long> load(static_cast<size_t>(parts), 0);
  long long total = 0;
  for (size_t k = 0; k < part.size(); ++k) {
    load[static_cast<size_t>(part[k])] += work[k];
    total += work[k];
  }
  c.imbalance = static_cast<double>(*std::max_element(load.begin(), load.end())) * parts / static_cast<double>(total);
  return c;
}

}  // namespace

TEST_CASE("the cut of one cavity: slabs of cell layers against METIS on the cell graph", "[.measure]") {
  for (const char* deck :
       {"/input_decks/bench/w1b_settled_N10000.k", "/input_decks/studies/ranks/settling_bed_2000.k"}) {
    const Model model = read_deck(std::string(PDAMP_SOURCE_DIR) + deck);
    ExplicitSolver solver(model, choose_time_step(model));
    const ParticleState& p = solver.particles();
    const size_t n = p.size();
    double r_max = 0.0;
    for (double r : p.radius) r_max = std::max(r_max, r);
    CellGrid grid;
    grid.build(p.x, 2.0 * r_max + solver.skin());
    // Each particle's work as the slabs weigh it: itself and its list entries.
    std::vector<long long> work(n, 1);
    const SolverState state = solver.save_state();
    for (const PairEntry& e : state.lists.pairs) ++work[static_cast<size_t>(e.i)], ++work[static_cast<size_t>(e.j)];
    for (const WallEntry& e : state.lists.walls) ++work[static_cast<size_t>(e.i)];
    std::printf("%s: %zu particles, %zu listed pairs, %lld layers\n", deck, n, state.lists.pairs.size(), grid.nz);
    for (int parts : {2, 3, 4, 8, 16}) {
      // Slabs: whole layers, each boundary where the work below reaches a share.
      std::vector<long long> layer_work(static_cast<size_t>(grid.nz) + 1, 0);
      for (size_t k = 0; k < n; ++k) layer_work[static_cast<size_t>(grid.layer_of(p.x[k])) + 1] += work[k];
      for (size_t z = 1; z < layer_work.size(); ++z) layer_work[z] += layer_work[z - 1];
      std::vector<long long> first(static_cast<size_t>(parts) + 1, grid.nz);
      first[0] = 0;
      for (int r = 1; r < parts; ++r) {
        const long long share = layer_work.back() * r / parts;
        long long z = std::lower_bound(layer_work.begin(), layer_work.end(), share) - layer_work.begin();
        if (z > 0 && share - layer_work[static_cast<size_t>(z) - 1] < layer_work[static_cast<size_t>(z)] - share) --z;
        first[static_cast<size_t>(r)] = std::clamp(z, first[static_cast<size_t>(r) - 1], grid.nz);
      }
      std::vector<int> slab(n);
      for (size_t k = 0; k < n; ++k)
        slab[k] =
            static_cast<int>(std::upper_bound(first.begin(), first.end(), grid.layer_of(p.x[k])) - first.begin()) - 1;
      // METIS k-way on the occupied cells.
      std::map<long long, int> vertex;
      for (size_t k = 0; k < n; ++k) vertex.emplace(grid.cell_of(p.x[k]), static_cast<int>(vertex.size()));
      std::vector<std::map<int, idx_t>> adjacent(vertex.size());
      std::vector<idx_t> vwgt(vertex.size(), 0);
      for (size_t k = 0; k < n; ++k) vwgt[static_cast<size_t>(vertex[grid.cell_of(p.x[k])])] += work[k];
      for (const PairEntry& e : state.lists.pairs) {
        const int a = vertex[grid.cell_of(p.x[static_cast<size_t>(e.i)])];
        const int b = vertex[grid.cell_of(p.x[static_cast<size_t>(e.j)])];
        if (a == b) continue;
        ++adjacent[static_cast<size_t>(a)][b];
        ++adjacent[static_cast<size_t>(b)][a];
      }
      std::vector<idx_t> xadj{0}, adjncy, adjwgt;
      for (const auto& list : adjacent) {
        for (const auto& [other, links] : list) {
          adjncy.push_back(other);
          adjwgt.push_back(links);
        }
        xadj.push_back(static_cast<idx_t>(adjncy.size()));
      }
      idx_t vertices = static_cast<idx_t>(vertex.size()), constraints = 1, k_parts = parts, cut = 0;
      std::vector<idx_t> cell_part(vertex.size(), 0);
      idx_t options[METIS_NOPTIONS];
      METIS_SetDefaultOptions(options);
      options[METIS_OPTION_SEED] = 1;
      REQUIRE(METIS_PartGraphKway(&vertices, &constraints, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                  adjwgt.data(), &k_parts, nullptr, nullptr, options, &cut,
                                  cell_part.data()) == METIS_OK);
      std::vector<int> metis(n);
      for (size_t k = 0; k < n; ++k)
        metis[k] = static_cast<int>(cell_part[static_cast<size_t>(vertex[grid.cell_of(p.x[k])])]);
      const Cut s = measure(state.lists.pairs, work, slab, parts), m = measure(state.lists.pairs, work, metis, parts);
      std::printf(
          "  %2d parts: slabs cut %6lld pairs, %6lld ghosts, imbalance %.3f | METIS cut %6lld pairs, %6lld ghosts, "
          "imbalance %.3f\n",
          parts, s.cut_pairs, s.ghosts, s.imbalance, m.cut_pairs, m.ghosts, m.imbalance);
    }
  }
}

}  // namespace pdamp
