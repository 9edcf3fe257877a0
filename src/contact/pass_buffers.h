#pragma once
// What the threaded force pass (contact/threaded_kernel.h) keeps between its stages: each contact's
// push on its particles, the slot events and fresh histories each thread logged, its watches, the
// work of every block, and the gather index (each particle's list entries in list order), rebuilt
// whenever the lists are.
#include <cstdint>
#include <utility>
#include <vector>

#include "contact/force_kernel.h"
#include "contact/neighbour_lists.h"
#include "contact/pass_blocks.h"

namespace pdamp {

/// What one touching pair does to its two particles this step (j takes -force).
struct PairPush {
  Vec3 force, torque_i, torque_j;
};

/// What one touching wall contact does to its particle.
struct WallPush {
  Vec3 force, torque;
};

/// A thread's slot events in list order: 2q for entry q that opened (its slot is given back), 2q + 1
/// for entry q that started touching (its history, computed from zero, is next in `histories`).
struct SlotEvents {
  std::vector<std::uint32_t> events;
  std::vector<double> histories;

  void clear() {
    events.clear();
    histories.clear();
  }
};

/// One thread's log of a pass; aligned so two threads never share a cache line.
struct alignas(64) ThreadLog {
  SlotEvents pair_events, wall_events;
  ContactWatch pair_watch, wall_watch;
};

class PassBuffers {
 public:
  explicit PassBuffers(int threads = 1) : logs(static_cast<size_t>(threads)) {}
  int threads() const { return static_cast<int>(logs.size()); }

  /// Sizes the buffers for these lists and builds the gather index, the threads' runs and the
  /// direct particles: once per list build (or restore), before the pass runs on the lists.
  void index(const NeighbourLists& lists, size_t particles);

  /// Thread t's run of whole blocks (pass_blocks.h), [first, end), in a team of `team`: for the
  /// planned team, runs of about equal contact entries, else of equal blocks. Every threaded phase
  /// gives a thread the particles of its run, so they stay in its cache from phase to phase.
  std::pair<int, int> block_run(int t, int team) const;
  std::pair<size_t, size_t> particle_run(int t, int team) const;

  std::vector<PairPush> pair_push;        ///< by pair entry; valid where the entry touches
  std::vector<WallPush> wall_push;        ///< by wall entry; valid where the entry touches
  std::vector<std::uint32_t> pair_start;  ///< particle k's references are refs[pair_start[k] .. pair_start[k+1])
  std::vector<std::uint32_t> refs;        ///< 2q when k is entry q's i, 2q + 1 when it is its j; in list order
  std::vector<std::uint32_t> wall_start;  ///< particle k's wall entries are [wall_start[k], wall_start[k+1])
  /// 1 where every entry of particle k (its pairs, either side, and its walls) falls in the run of
  /// the thread that owns k: that thread adds k's forces directly, in list order. The others are
  /// `shared`: their pushes are gathered after the pass.
  std::vector<std::uint8_t> direct;
  std::vector<std::uint32_t> shared;
  std::vector<BlockWork> pair_work, wall_work;  ///< by block (pass_blocks.h)
  std::vector<ThreadLog> logs;                  ///< by thread

 private:
  void plan_runs(const NeighbourLists& lists, size_t particles);

  std::vector<int> run_start_;  ///< first block of each thread's run, and the block count
  size_t particles_ = 0;
};

}  // namespace pdamp
