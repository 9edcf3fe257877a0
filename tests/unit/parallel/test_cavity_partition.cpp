// The cavities' partition among ranks (parallel/cavity_partition.h).
#include <catch2/catch.hpp>
#include <numeric>

#include "deck/deck_reader.h"
#include "parallel/cavity_partition.h"

namespace pdamp {
namespace {

Model sixteen_cavities() { return read_deck(PDAMP_SOURCE_DIR "/input_decks/studies/ranks/sixteen_cavities.k"); }

}  // namespace

TEST_CASE("METIS splits sixteen equal cavities evenly, the same way every time", "[parallel][partition]") {
  const Model model = sixteen_cavities();
  const std::vector<double> weight = cavity_weights(model);
  REQUIRE(weight.size() == 16);
  for (double w : weight) CHECK(w == 12.0);  // N_PER spheres each
  for (int ranks : {2, 3, 4}) {
    const CavityPartition p = partition_cavities(model, ranks, weight);
    REQUIRE(p.owner.size() == 16);
    std::vector<int> held(static_cast<size_t>(ranks), 0);
    for (int r : p.owner) {
      REQUIRE(r >= 0);
      REQUIRE(r < ranks);
      ++held[static_cast<size_t>(r)];
    }
    // 16 cavities: 8/8, 6/5/5 (ceil 16/3 = 6), 4/4/4/4 at best; METIS may leave one more.
    const int best = (16 + ranks - 1) / ranks;
    for (int h : held) CHECK(h <= best + 1);
    CHECK(std::accumulate(p.rank_weight.begin(), p.rank_weight.end(), 0.0) == 192.0);
    CHECK(p.imbalance() <= static_cast<double>(best + 1) / (16.0 / ranks));
    CHECK(p.cut_links > 0);  // the frame node joins them all
    CHECK(partition_cavities(model, ranks, weight).owner == p.owner);
  }
}

TEST_CASE("a heavy cavity gets a rank of its own when that balances the work", "[parallel][partition]") {
  const Model model = sixteen_cavities();
  std::vector<double> weight(16, 10.0);
  weight[5] = 150.0;  // as heavy as the other fifteen together
  const CavityPartition p = partition_cavities(model, 2, weight);
  int with_heavy = 0;
  for (size_t c = 0; c < 16; ++c) with_heavy += p.owner[c] == p.owner[5] ? 1 : 0;
  CHECK(with_heavy <= 2);
  CHECK(p.imbalance() < 1.1);
}

TEST_CASE("no more cavities than ranks: one cavity per rank; one rank: all on rank 0", "[parallel][partition]") {
  const Model model = sixteen_cavities();
  const std::vector<double> weight = cavity_weights(model);
  const CavityPartition many = partition_cavities(model, 20, weight);
  for (int c = 0; c < 16; ++c) CHECK(many.owner[static_cast<size_t>(c)] == c);
  const CavityPartition one = partition_cavities(model, 1, weight);
  for (int r : one.owner) CHECK(r == 0);
  CHECK(one.cut_links == 0);
  CHECK(one.imbalance() == 1.0);
}

TEST_CASE("a cavity too heavy for one rank is split in space over every rank, the others stay whole",
          "[parallel][partition]") {
  const Model model = sixteen_cavities();
  std::vector<double> weight(16, 10.0);
  weight[5] = 1000.0;  // 87 % of the work: no rank could hold it whole and be balanced
  const CavityPartition p = partition_cavities(model, 3, weight);
  CHECK(p.owner[5] == kSplitCavity);
  for (size_t c = 0; c < 16; ++c)
    if (c != 5) CHECK((p.owner[c] >= 0 && p.owner[c] < 3));
  CHECK(p.imbalance() < 1.1);  // its slabs are shared equally
  CHECK(p.method.find("split in space") != std::string::npos);
  // One cavity alone on two ranks is split; at 1.25 fair shares it is not.
  CHECK(partition_cavities(model, 2, std::vector<double>(16, 1.0)).owner[0] != kSplitCavity);
  std::vector<double> heavy(16, 1.0);
  heavy[0] = 15.0 * 1.25 / 0.75 + 1e-9;  // just past 1.25 x (its share of the total is 1.25 / 2)
  CHECK(partition_cavities(model, 2, heavy).owner[0] == kSplitCavity);
  heavy[0] = 15.0 * 1.25 / 0.75 - 1e-9;
  CHECK(partition_cavities(model, 2, heavy).owner[0] != kSplitCavity);
}

TEST_CASE("list entries add to a cavity's weight", "[parallel][partition]") {
  const Model model = sixteen_cavities();
  std::vector<long long> entries(16, 0);
  entries[3] = 100;
  const std::vector<double> weight = cavity_weights(model, entries);
  CHECK(weight[3] == 112.0);
  CHECK(weight[4] == 12.0);
}

}  // namespace pdamp
