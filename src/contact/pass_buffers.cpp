#include "contact/pass_buffers.h"

#include <algorithm>

namespace pdamp {

std::pair<int, int> PassBuffers::block_run(int t, int team) const {
  if (team == threads()) return {run_start_[static_cast<size_t>(t)], run_start_[static_cast<size_t>(t) + 1]};
  const int blocks = run_start_.back();
  return {blocks * t / team, blocks * (t + 1) / team};
}

std::pair<size_t, size_t> PassBuffers::particle_run(int t, int team) const {
  const auto [first, end] = block_run(t, team);
  return {std::min(particles_, static_cast<size_t>(first) * kBlockParticles),
          std::min(particles_, static_cast<size_t>(end) * kBlockParticles)};
}

void PassBuffers::plan_runs(const NeighbourLists& lists, size_t particles) {
  const int blocks = static_cast<int>((particles + kBlockParticles - 1) / kBlockParticles);
  std::vector<size_t> entries(static_cast<size_t>(blocks) + 1, 0);  // prefix sums by block
  for (const PairEntry& e : lists.pairs) ++entries[static_cast<size_t>(block_of(e.i)) + 1];
  for (const WallEntry& e : lists.walls) ++entries[static_cast<size_t>(block_of(e.i)) + 1];
  for (int b = 0; b < blocks; ++b) entries[static_cast<size_t>(b) + 1] += entries[static_cast<size_t>(b)];
  run_start_.assign(static_cast<size_t>(threads()) + 1, blocks);
  run_start_[0] = 0;
  for (int t = 1; t < threads(); ++t) {
    const size_t target = entries.back() * static_cast<size_t>(t) / static_cast<size_t>(threads());
    const auto at = std::lower_bound(entries.begin(), entries.end(), target) - entries.begin();
    run_start_[static_cast<size_t>(t)] = std::max(run_start_[static_cast<size_t>(t) - 1], static_cast<int>(at));
  }
}

void PassBuffers::index(const NeighbourLists& lists, size_t particles) {
  const size_t blocks = (particles + kBlockParticles - 1) / kBlockParticles;
  pair_work.resize(blocks);
  wall_work.resize(blocks);
  particles_ = particles;
  // Finite values everywhere: the gather reads every entry's push, touching or not, and keeps
  // only the touching ones (threaded_kernel.h).
  pair_push.resize(lists.pairs.size(), PairPush{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  wall_push.resize(lists.walls.size(), WallPush{Vec3::Zero(), Vec3::Zero()});
  // Counting sort of the references by particle; filling in list order keeps each particle's
  // references in list order, the order the serial pass adds them in.
  pair_start.assign(particles + 1, 0);
  for (const PairEntry& e : lists.pairs) {
    ++pair_start[static_cast<size_t>(e.i) + 1];
    ++pair_start[static_cast<size_t>(e.j) + 1];
  }
  for (size_t k = 0; k < particles; ++k) pair_start[k + 1] += pair_start[k];
  refs.resize(2 * lists.pairs.size());
  std::vector<std::uint32_t> fill(pair_start.begin(), pair_start.end() - 1);
  for (size_t q = 0; q < lists.pairs.size(); ++q) {
    const PairEntry& e = lists.pairs[q];
    refs[fill[static_cast<size_t>(e.i)]++] = static_cast<std::uint32_t>(2 * q);
    refs[fill[static_cast<size_t>(e.j)]++] = static_cast<std::uint32_t>(2 * q + 1);
  }
  wall_start.assign(particles + 1, 0);
  for (const WallEntry& e : lists.walls) ++wall_start[static_cast<size_t>(e.i) + 1];
  for (size_t k = 0; k < particles; ++k) wall_start[k + 1] += wall_start[k];

  plan_runs(lists, particles);
  // A particle is direct when the entries it appears in all have their i in its owner's run.
  std::vector<int> lowest(particles), highest(particles);
  for (size_t k = 0; k < particles; ++k) lowest[k] = highest[k] = static_cast<int>(k);
  for (const PairEntry& e : lists.pairs) {
    lowest[static_cast<size_t>(e.j)] = std::min(lowest[static_cast<size_t>(e.j)], e.i);
    highest[static_cast<size_t>(e.j)] = std::max(highest[static_cast<size_t>(e.j)], e.i);
  }
  direct.assign(particles, 0);
  shared.clear();
  for (int t = 0; t < threads(); ++t) {
    const auto [first_particle, end_particle] = particle_run(t, threads());
    const int first = static_cast<int>(first_particle), end = static_cast<int>(end_particle);
    for (int k = first; k < end; ++k) {
      const size_t u = static_cast<size_t>(k);
      direct[u] = lowest[u] >= first && highest[u] < end;
      if (!direct[u]) shared.push_back(static_cast<std::uint32_t>(k));
    }
  }
}

}  // namespace pdamp
