// A run's whole state split among ranks and put together again (parallel/state_partition.h), and
// the bytes it travels as (parallel/state_bytes.h).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>

#include "core/error.h"
#include "deck/deck_reader.h"
#include "parallel/state_bytes.h"
#include "parallel/state_partition.h"
#include "solver/explicit_solver.h"
#include "solver/time_step.h"

namespace pdamp {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// The history values of every touching entry, in list order: pairs then walls.
std::vector<double> histories_in_list_order(const SolverState& s) {
  std::vector<double> h;
  const size_t stride = static_cast<size_t>(s.store.stride);
  auto add = [&](int slot) {
    if (slot < 0) return;
    h.insert(h.end(), s.store.data.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(slot) * stride),
             s.store.data.begin() + static_cast<std::ptrdiff_t>((static_cast<size_t>(slot) + 1) * stride));
  };
  for (const PairEntry& e : s.lists.pairs) add(e.slot);
  for (const WallEntry& e : s.lists.walls) add(e.slot);
  return h;
}

/// The 16-cavity deck stepped until its spheres touch one another and the walls.
SolverState stepped_state(const Model& model) {
  ExplicitSolver solver(model, choose_time_step(model));
  while (solver.steps() < 150000) solver.step();
  return solver.save_state();
}

}  // namespace

TEST_CASE("a state split among three ranks and put together again is the serial state", "[parallel][state]") {
  DeckOptions options;
  options.overrides = {{"T_END", "0.03"}};
  const Model model = read_deck(PDAMP_SOURCE_DIR "/input_decks/studies/ranks/sixteen_cavities.k", options);
  const SolverState whole = stepped_state(model);
  REQUIRE(whole.store.active >= 10);  // contacts to carry (20 at this step)
  std::vector<int> owner(16);
  for (int c = 0; c < 16; ++c) owner[static_cast<size_t>(c)] = (c * 7) % 3;  // scattered on purpose

  std::vector<SolverState> parts;
  size_t particles = 0, pairs = 0, walls = 0;
  for (int r = 0; r < 3; ++r) {
    parts.push_back(part_of_state(whole, owner, r));
    const SolverState& part = parts.back();
    for (int cavity : part.particles.cavity) REQUIRE(owner[static_cast<size_t>(cavity)] == r);
    for (const PairEntry& e : part.lists.pairs) {
      REQUIRE(e.i >= 0);
      REQUIRE(static_cast<size_t>(e.j) < part.particles.size());
    }
    const size_t touching = histories_in_list_order(part).size() / static_cast<size_t>(part.store.stride);
    CHECK(part.store.active == static_cast<long long>(touching));
    particles += part.particles.size();
    pairs += part.lists.pairs.size();
    walls += part.lists.walls.size();
    CHECK((r == 0 ? whole.work.pp_normal : 0.0) == part.work.pp_normal);
  }
  CHECK(particles == whole.particles.size());
  CHECK(pairs == whole.lists.pairs.size());
  CHECK(walls == whole.lists.walls.size());

  const SolverState back = whole_state(parts);
  // The serial order is cavity after cavity, so the particles come back in it, bit for bit.
  CHECK(same_bits(back.particles.node_id, whole.particles.node_id));
  CHECK(same_bits(back.particles.x, whole.particles.x));
  CHECK(same_bits(back.particles.v, whole.particles.v));
  CHECK(same_bits(back.particles.force, whole.particles.force));
  CHECK(same_bits(back.particles.x_at_build, whole.particles.x_at_build));
  REQUIRE(back.lists.pairs.size() == whole.lists.pairs.size());
  for (size_t q = 0; q < whole.lists.pairs.size(); ++q) {
    const PairEntry &a = back.lists.pairs[q], &b = whole.lists.pairs[q];
    REQUIRE((a.i == b.i && a.j == b.j && a.i_node == b.i_node && (a.slot < 0) == (b.slot < 0)));
  }
  REQUIRE(back.lists.walls.size() == whole.lists.walls.size());
  for (size_t q = 0; q < whole.lists.walls.size(); ++q)
    REQUIRE((back.lists.walls[q].i == whole.lists.walls[q].i && back.lists.walls[q].wall == whole.lists.walls[q].wall));
  CHECK(histories_in_list_order(back) == histories_in_list_order(whole));
  CHECK(back.store.active == whole.store.active);
  CHECK(back.work.pp_normal == whole.work.pp_normal);  // rank 0 carried it, the others added zeros
  CHECK(same_bits(back.structure.u, whole.structure.u));
  CHECK(back.time == whole.time);
}

TEST_CASE("a split cavity's state in slabs on three ranks, with ghosts, put together again", "[parallel][state]") {
  DeckOptions options;
  options.overrides = {{"NSTEPS", "200"}};
  const Model model = read_deck(PDAMP_SOURCE_DIR "/input_decks/bench/w1b_settled_N64.k", options);
  REQUIRE(model.cavities.size() == 1);
  ExplicitSolver solver(model, choose_time_step(model));
  for (int k = 0; k < 200; ++k) solver.step();
  const SolverState whole = solver.save_state();
  REQUIRE(whole.store.active >= 40);  // a settled bed: its contacts touch

  const std::vector<int> owner{kSplitCavity};
  std::vector<SolverState> own_parts;
  size_t ghosts = 0, crossing = 0;
  long long next_key = 0;
  for (int r = 0; r < 3; ++r) {
    SlabPlacement at;
    const SolverState part = part_of_state(whole, owner, r, 3, &at);
    REQUIRE(at.size() == part.particles.size());
    // Its own particles are the r-th run of the cavity's order, in that order; the ghosts are others'.
    std::vector<size_t> own;
    long long last_key = -1;
    for (size_t k = 0; k < at.size(); ++k) {
      CHECK(at.key[k] > last_key);
      last_key = at.key[k];
      CHECK((at.ghost[k] != 0) == (at.holder[k] != r));
      if (at.ghost[k]) continue;
      CHECK(at.key[k] == next_key++);
      own.push_back(k);
    }
    ghosts += at.size() - own.size();
    // Every pair has one side here at least; its ghosts are there for these pairs alone.
    std::vector<char> paired(at.size(), 0);
    for (const PairEntry& e : part.lists.pairs) {
      REQUIRE((!at.ghost[static_cast<size_t>(e.i)] || !at.ghost[static_cast<size_t>(e.j)]));
      paired[static_cast<size_t>(e.i)] = paired[static_cast<size_t>(e.j)] = 1;
      crossing += at.ghost[static_cast<size_t>(e.i)] || at.ghost[static_cast<size_t>(e.j)] ? 1 : 0;
    }
    for (size_t k = 0; k < at.size(); ++k)
      if (at.ghost[k]) CHECK(paired[k]);
    for (const WallEntry& e : part.lists.walls) CHECK(!at.ghost[static_cast<size_t>(e.i)]);
    // What the rank's solver saves (ExplicitSolver::save_state): its own particles, and the pairs
    // whose i it owns.
    SolverState mine = part;
    mine.particles.reorder(own);
    mine.particles.resize(own.size());
    mine.lists.pairs.erase(std::remove_if(mine.lists.pairs.begin(), mine.lists.pairs.end(),
                                          [&](const PairEntry& e) { return at.ghost[static_cast<size_t>(e.i)] != 0; }),
                           mine.lists.pairs.end());
    own_parts.push_back(mine);
  }
  CHECK(next_key == static_cast<long long>(whole.particles.size()));
  CHECK(ghosts > 0);
  CHECK(crossing > 0);
  CHECK_THROWS_AS(part_of_state(whole, owner, 0, 3), RunError);  // ghosts need a placement

  const SolverState back = whole_state(own_parts);
  CHECK(same_bits(back.particles.node_id, whole.particles.node_id));
  CHECK(same_bits(back.particles.x, whole.particles.x));
  CHECK(same_bits(back.particles.v, whole.particles.v));
  REQUIRE(back.lists.pairs.size() == whole.lists.pairs.size());
  for (size_t q = 0; q < whole.lists.pairs.size(); ++q) {
    const PairEntry &a = back.lists.pairs[q], &b = whole.lists.pairs[q];
    REQUIRE((a.i == b.i && a.j == b.j && a.i_node == b.i_node && (a.slot < 0) == (b.slot < 0)));
  }
  REQUIRE(back.lists.walls.size() == whole.lists.walls.size());
  CHECK(histories_in_list_order(back) == histories_in_list_order(whole));
  CHECK(back.work.pp_normal == whole.work.pp_normal);
}

TEST_CASE("a state travels as bytes and back unchanged; cut bytes are refused", "[parallel][state]") {
  DeckOptions options;
  options.overrides = {{"T_END", "0.03"}};
  const Model model = read_deck(PDAMP_SOURCE_DIR "/input_decks/studies/ranks/sixteen_cavities.k", options);
  const SolverState s = stepped_state(model);
  const std::vector<unsigned char> bytes = state_bytes(s);
  CHECK(state_bytes(state_from_bytes(bytes)) == bytes);
  const SolverState back = state_from_bytes(bytes);
  CHECK(same_bits(back.particles.x, s.particles.x));
  CHECK(same_bits(back.store.data, s.store.data));
  CHECK(back.lists.pairs.size() == s.lists.pairs.size());
  std::vector<unsigned char> cut(bytes.begin(), bytes.end() - 5);
  CHECK_THROWS_AS(state_from_bytes(cut), RunError);
  std::vector<unsigned char> longer = bytes;
  longer.push_back(0);
  CHECK_THROWS_AS(state_from_bytes(longer), RunError);
}

}  // namespace pdamp
