#pragma once
// The force pass of ForceKernel<Normal, Tangential> on several threads, with the serial pass's
// results bit for bit, whatever the thread count:
//  1. each thread takes a run of whole blocks (pass_blocks.h) and computes its pairs and walls: it
//     adds them at once to the particles whose every contact lies in its run (PassBuffers::direct,
//     in list order, as the serial pass does), pushes them for the others, sums the blocks' work,
//     and logs the slots to give back or take (a new contact's history is computed from zero in
//     the log, as a freshly zeroed slot would be);
//  2. one thread replays the slot events in list order (the store hands out the serial pass's
//     slots), merges the watches in list order, adds the blocks' work in block order and sums the
//     cavities' reactions in wall-list order;
//  3. each shared particle gathers its pushes in list order, pairs then walls: the serial pass's
//     order of additions to that particle.
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "contact/force_kernel.h"
#include "contact/pass_buffers.h"

namespace pdamp {

template <class Normal, class Tangential>
struct ThreadedKernel {
  using Kernel = ForceKernel<Normal, Tangential>;
  static constexpr int kStride = Kernel::kStride;

  static void pass(ParticleState& p, NeighbourLists& lists, ContactStore& store, const ContactContext& ctx,
                   ContactWork& work, ContactWatch& watch, PassBuffers& b) {
#pragma omp parallel num_threads(b.threads())
    {
      const int t = omp_get_thread_num(), team = omp_get_num_threads();
      // A team smaller than asked (OMP_THREAD_LIMIT) has other runs: every particle is gathered then.
      const bool planned = team == b.threads();
      const auto [first_block, end_block] = b.block_run(t, team);
      ThreadLog& log = b.logs[static_cast<size_t>(t)];
      compute_pairs(p, lists.pairs, store, ctx, b, log, first_block, end_block, planned);
      compute_walls(p, lists.walls, store, ctx, b, log, first_block, end_block, planned);
#pragma omp barrier
#pragma omp single
      finish(lists, store, ctx, work, watch, b, team);
      if (planned) {
#pragma omp for schedule(static)
        for (size_t s = 0; s < b.shared.size(); ++s) gather(p, lists, b, b.shared[s]);
      } else {
#pragma omp for schedule(static)
        for (size_t k = 0; k < p.size(); ++k) gather(p, lists, b, k);
      }
    }
  }

  /// Entries [first, end) of a list sorted by particle whose particles lie in blocks [b0, b1).
  template <class Entry>
  static std::pair<size_t, size_t> entries_of_blocks(const std::vector<Entry>& list, int b0, int b1) {
    auto before = [](int block) { return [block](const Entry& e) { return block_of(e.i) < block; }; };
    const size_t first = static_cast<size_t>(std::partition_point(list.begin(), list.end(), before(b0)) - list.begin());
    const size_t end = static_cast<size_t>(std::partition_point(list.begin(), list.end(), before(b1)) - list.begin());
    return {first, end};
  }

  /// The history a touching entry works on: its slot's, or a zeroed one in the log for a new contact.
  static double* history_for(int slot, size_t q, ContactStore& store, SlotEvents& log) {
    if (slot >= 0) return store.slot(slot);
    log.events.push_back(static_cast<std::uint32_t>(2 * q + 1));
    const size_t at = log.histories.size();
    log.histories.resize(at + kStride, 0.0);
    return log.histories.data() + at;
  }

  [[gnu::flatten]] static void compute_pairs(ParticleState& p, const std::vector<PairEntry>& list, ContactStore& store,
                                             const ContactContext& ctx, PassBuffers& b, ThreadLog& log, int b0, int b1,
                                             bool planned) {
    log.pair_events.clear();
    log.pair_watch = ContactWatch{};
    for (int block = b0; block < b1; ++block) b.pair_work[static_cast<size_t>(block)] = BlockWork{};
    const auto [first, end] = entries_of_blocks(list, b0, b1);
    BlockWork block;  // a local: the pass's stores to particles cannot alias it
    int block_id = -1;
    for (size_t q = first; q < end; ++q) {
      const PairEntry& e = list[q];
      if (block_of(e.i) != block_id) {
        if (block_id >= 0) b.pair_work[static_cast<size_t>(block_id)] = block;
        block_id = block_of(e.i);
        block = BlockWork{};
        block.used = true;
      }
      Vec3 d;
      double dist2, rsum;
      if (!Kernel::pair_touches(p, e, d, dist2, rsum)) {
        if (e.slot < 0) continue;
        const ContactOutcome o = Kernel::pair_opened(p, e, d, store.slot(e.slot), ctx);
        if (books_work(ctx, e.i)) {
          block.normal -= o.work_normal;
          block.tangential -= o.work_tangential;
        }
        log.pair_events.events.push_back(static_cast<std::uint32_t>(2 * q));
        continue;
      }
      double* h = history_for(e.slot, q, store, log.pair_events);
      ContactOutcome o = Kernel::pair_contact(p, e, d, dist2, rsum, h, ctx, log.pair_watch);
      if (!books_work(ctx, e.i)) o.work_normal = o.work_tangential = 0.0;
      const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
      const bool direct_i = planned && b.direct[i], direct_j = planned && b.direct[j];
      if (direct_i) {
        p.force[i] += o.force;
        p.torque[i] += o.torque_i;
      }
      if (direct_j) {
        p.force[j] -= o.force;
        p.torque[j] += o.torque_j;
      }
      if (!direct_i || !direct_j) b.pair_push[q] = {o.force, o.torque_i, o.torque_j};
      block.normal -= o.work_normal;
      block.tangential -= o.work_tangential;
    }
    if (block_id >= 0) b.pair_work[static_cast<size_t>(block_id)] = block;
  }

  [[gnu::flatten]] static void compute_walls(ParticleState& p, const std::vector<WallEntry>& list, ContactStore& store,
                                             const ContactContext& ctx, PassBuffers& b, ThreadLog& log, int b0, int b1,
                                             bool planned) {
    log.wall_events.clear();
    log.wall_watch = ContactWatch{};
    for (int block = b0; block < b1; ++block) b.wall_work[static_cast<size_t>(block)] = BlockWork{};
    const auto [begin, end] = entries_of_blocks(list, b0, b1);
    std::vector<WallContact>& geometry = Kernel::wall_geometry_buffer();
    for (size_t first = begin; first < end;) {
      const size_t last = Kernel::particle_end(list, first);
      BlockWork& block = b.wall_work[static_cast<size_t>(block_of(list[first].i))];
      block.used = true;
      if (ctx.has_facets) Kernel::wall_geometry(p, list, first, last, ctx, geometry);
      for (size_t q = first; q < last; ++q) {
        const WallEntry& e = list[q];
        const WallContact g = ctx.has_facets ? geometry[q - first] : Kernel::entry_geometry(p, e, ctx);
        Kernel::watch_escape(g, e, ctx, log.wall_watch);
        if (g.overlap <= 0.0) {
          if (e.slot < 0) continue;
          const ContactOutcome o = Kernel::wall_opened(p, e, g, store.slot(e.slot), ctx);
          block.normal -= o.work_normal;
          block.tangential -= o.work_tangential;
          log.wall_events.events.push_back(static_cast<std::uint32_t>(2 * q));
          continue;
        }
        double* h = history_for(e.slot, q, store, log.wall_events);
        const ContactOutcome o = Kernel::wall_force(p, e, g, h, ctx, log.wall_watch);
        b.wall_push[q] = {o.force, o.torque_i};  // the cavities' reactions are summed from these
        if (planned && b.direct[static_cast<size_t>(e.i)]) {
          p.force[static_cast<size_t>(e.i)] += o.force;
          p.torque[static_cast<size_t>(e.i)] += o.torque_i;
        }
        block.normal -= o.work_normal;
        block.tangential -= o.work_tangential;
      }
      first = last;
    }
  }

  /// Slots given back and taken in list order, as the serial pass does them.
  template <class Entry>
  static void replay(const SlotEvents& log, std::vector<Entry>& list, ContactStore& store) {
    const double* history = log.histories.data();
    for (const std::uint32_t event : log.events) {
      Entry& e = list[event / 2];
      if (event % 2 == 0) {
        store.release(e.slot);
        e.slot = -1;
      } else {
        e.slot = store.allocate();
        std::memcpy(store.slot(e.slot), history, sizeof(double) * kStride);
        history += kStride;
      }
    }
  }

  /// The first worst overlap and the first escape, as the serial pass keeps them.
  static void merge_watch(const ContactWatch& w, ContactWatch& into) {
    if (w.worst_overlap > into.worst_overlap) {
      into.worst_overlap = w.worst_overlap;
      into.worst_i = w.worst_i;
      into.worst_j = w.worst_j;
      into.worst_wall = w.worst_wall;
    }
    if (into.escaped < 0 && w.escaped >= 0) {
      into.escaped = w.escaped;
      into.escaped_wall = w.escaped_wall;
    }
  }

  static void finish(NeighbourLists& lists, ContactStore& store, const ContactContext& ctx, ContactWork& work,
                     ContactWatch& watch, PassBuffers& b, int team) {
    for (int t = 0; t < team; ++t) replay(b.logs[static_cast<size_t>(t)].pair_events, lists.pairs, store);
    for (int t = 0; t < team; ++t) replay(b.logs[static_cast<size_t>(t)].wall_events, lists.walls, store);
    for (int t = 0; t < team; ++t) merge_watch(b.logs[static_cast<size_t>(t)].pair_watch, watch);
    for (int t = 0; t < team; ++t) merge_watch(b.logs[static_cast<size_t>(t)].wall_watch, watch);
    for (const BlockWork& w : b.pair_work) w.add_to(work.pp_normal, work.pp_tangential);
    for (const BlockWork& w : b.wall_work) w.add_to(work.pw_normal, work.pw_tangential);
    for (size_t q = 0; q < lists.walls.size(); ++q)
      if (lists.walls[q].slot >= 0) {
        const int cavity = (*ctx.walls)[static_cast<size_t>(lists.walls[q].wall)].cavity;
        (*ctx.cavity_force)[static_cast<size_t>(cavity)] -= b.wall_push[q].force;
        if (ctx.reaction_log) ctx.reaction_log->push_back({cavity, b.wall_push[q].force});
      }
  }

  /// Branch-free: whether an entry touches is data, and a mispredicted branch per reference would
  /// cost more than the additions. A select keeps the serial bits (adding a zero would not: -0 + 0).
  static void gather(ParticleState& p, const NeighbourLists& lists, const PassBuffers& b, size_t k) {
    Vec3 force = p.force[k], torque = p.torque[k];
    for (std::uint32_t r = b.pair_start[k]; r < b.pair_start[k + 1]; ++r) {
      const std::uint32_t ref = b.refs[r], q = ref / 2;
      const bool touching = lists.pairs[q].slot >= 0, is_j = ref % 2 != 0;
      const PairPush& push = b.pair_push[q];
      const Vec3 f = force + (is_j ? -1.0 : 1.0) * push.force;
      const Vec3 t = torque + (is_j ? push.torque_j : push.torque_i);
      force = select(touching, f, force);
      torque = select(touching, t, torque);
    }
    for (std::uint32_t q = b.wall_start[k]; q < b.wall_start[k + 1]; ++q) {
      const bool touching = lists.walls[q].slot >= 0;
      force = select(touching, force + b.wall_push[q].force, force);
      torque = select(touching, torque + b.wall_push[q].torque, torque);
    }
    p.force[k] = force;
    p.torque[k] = torque;
  }

  static Vec3 select(bool take, const Vec3& a, const Vec3& b) {
    return {take ? a.x() : b.x(), take ? a.y() : b.y(), take ? a.z() : b.z()};
  }
};

}  // namespace pdamp
