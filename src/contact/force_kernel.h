#pragma once
// The contact force pass, specialised at compile time for one normal and one tangential law (every
// pair of registered laws is instantiated by contact_laws.cpp). Per contact it finds the geometry,
// evaluates the laws, applies forces and torques to both sides, and integrates the work the contact
// absorbs with the trapezoidal rule that matches velocity Verlet, so the energy ledger balances.
//
// History slot layout (HistorySlot): the normal and tangential force on i at the last step, the
// elastic energy each law holds, then the laws' own history (kHistory doubles each).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "contact/contact_store.h"
#include "contact/laws/contact_input.h"
#include "contact/laws/material_pair.h"
#include "contact/neighbour_lists.h"
#include "contact/pass_blocks.h"
#include "contact/walls.h"
#include "state/particle_state.h"

namespace pdamp {

/// The kernel's own slots in every contact's history.
struct HistorySlot {
  static constexpr int kNormalForce = 0;       ///< [0..2] normal force on i at the last step
  static constexpr int kTangentialForce = 3;   ///< [3..5] tangential force on i at the last step
  static constexpr int kNormalEnergy = 6;      ///< elastic energy the normal law holds
  static constexpr int kTangentialEnergy = 7;  ///< elastic energy the tangential law holds
  static constexpr int kCount = 8;             ///< the laws' history starts here
};

/// Names of the kernel's slots, in order.
inline std::vector<std::string> kernel_slot_names() {
  return {"normal force x",     "normal force y",     "normal force z",       "tangential force x",
          "tangential force y", "tangential force z", "normal stored energy", "tangential stored energy"};
}

/// Work absorbed by contacts so far, by mechanism (energy).
struct ContactWork {
  double pp_normal = 0.0, pp_tangential = 0.0, pw_normal = 0.0, pw_tangential = 0.0;
};

/// The worst contact seen in a pass, for the run's failure checks.
struct ContactWatch {
  double worst_overlap = 0.0;  ///< overlap / smaller radius, recorded only beyond the context's limit
  int worst_i = -1, worst_j = -1, worst_wall = -1;
  int escaped = -1;  ///< a particle whose centre crossed a wall, or -1
  int escaped_wall = -1;
};

/// One touching wall contact's force on its particle, and the cavity that takes it back: the
/// cavities' reactions summed in the serial run's order when a cavity is split over ranks.
struct WallReaction {
  int cavity = 0;
  Vec3 force = Vec3::Zero();
};

/// What the force pass needs besides the particles.
struct ContactContext {
  const std::vector<MaterialPair>* pp_table = nullptr;  ///< [mat_i * n + mat_j]
  const std::vector<MaterialPair>* pw_table = nullptr;  ///< [mat_particle * n + mat_wall]
  int material_count = 0;
  double dt = 0.0;
  const std::vector<WallPrimitive>* walls = nullptr;
  const std::vector<Vec3>* cavity_offset = nullptr;    ///< translation of each cavity since the start
  const std::vector<Vec3>* cavity_velocity = nullptr;  ///< at the half step
  std::vector<Vec3>* cavity_force = nullptr;           ///< out: the particles' force on each cavity
  double overlap_limit = 0.05;  ///< overlaps beyond this fraction of the smaller radius are reported
  bool has_facets = false;      ///< some wall is a triangle (facet duplicates must be resolved)
  /// 1 for a particle another rank owns (solver/cavity_slabs.h), null when there is none: a pair
  /// whose i is one is computed here for the force on j, and its work is booked by i's owner.
  const std::uint8_t* ghost = nullptr;
  std::vector<WallReaction>* reaction_log = nullptr;  ///< out, when not null: the wall forces in list order
};

/// Whether a contact of particle i books its work on this rank.
inline bool books_work(const ContactContext& ctx, int i) { return !ctx.ghost || !ctx.ghost[i]; }

/// What one contact does to its particles in a step: the force on i (j takes -force), the torques,
/// and the work it absorbed; the pass applies it.
struct ContactOutcome {
  Vec3 force = Vec3::Zero();
  Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
  double work_normal = 0.0, work_tangential = 0.0;  ///< subtracted from the ledger's totals
};

template <class Normal, class Tangential>
struct ForceKernel {
  static constexpr int kStride = HistorySlot::kCount + Normal::kHistory + Tangential::kHistory;

  /// The work of the contact's force over the step (trapezoidal, as velocity Verlet moves), into
  /// `o`; the step's forces become the history's last forces.
  static void apply_work(double* h, const Vec3& fn, const Vec3& ft, const Vec3& v_rel, double dt, ContactOutcome& o) {
    double* last_fn = h + HistorySlot::kNormalForce;
    double* last_ft = h + HistorySlot::kTangentialForce;
    o.work_normal = 0.5 * dt * (Vec3(last_fn[0], last_fn[1], last_fn[2]) + fn).dot(v_rel);
    o.work_tangential = 0.5 * dt * (Vec3(last_ft[0], last_ft[1], last_ft[2]) + ft).dot(v_rel);
    last_fn[0] = fn.x(), last_fn[1] = fn.y(), last_fn[2] = fn.z();
    last_ft[0] = ft.x(), last_ft[1] = ft.y(), last_ft[2] = ft.z();
  }

  /// Both laws on one contact: the normal force on i (-F_n n) and the tangential one, with the
  /// elastic energies they hold written to the history.
  struct ContactForce {
    Vec3 normal, tangential;
  };
  [[gnu::always_inline]] static ContactForce evaluate_laws(ContactInput& c, const MaterialPair& mp, double* h) {
    double stored_n = 0.0, stored_t = 0.0;
    const double fn = Normal::force(c, mp, h + HistorySlot::kCount, stored_n);
    const Vec3 ft = Tangential::force(c, mp, fn, h + HistorySlot::kCount + Normal::kHistory, stored_t);
    h[HistorySlot::kNormalEnergy] = stored_n;
    h[HistorySlot::kTangentialEnergy] = stored_t;
    return {-fn * c.normal, ft};
  }

  /// Records contact i's overlap when it is past the limit and the worst so far.
  [[gnu::always_inline]] static void watch_overlap(double overlap, double r_min, int i, int j, int wall,
                                                   const ContactContext& ctx, ContactWatch& watch) {
    // Only an overlap beyond the limit needs a closer look (a division per contact is not cheap).
    if (overlap > ctx.overlap_limit * r_min && overlap > watch.worst_overlap * r_min) {
      watch.worst_overlap = overlap / r_min;
      watch.worst_i = i;
      watch.worst_j = j;
      watch.worst_wall = wall;
    }
  }

  /// A contact that opened: its last work goes to the ledger and its history slot back to the store.
  static void close(const ContactOutcome& o, int& slot, ContactStore& store, double& normal, double& tangential) {
    normal -= o.work_normal;
    tangential -= o.work_tangential;
    store.release(slot);
    slot = -1;
  }

  /// Whether pair e touches: d = x_j - x_i, and the sum of radii.
  [[gnu::always_inline]] static bool pair_touches(const ParticleState& p, const PairEntry& e, Vec3& d, double& dist2,
                                                  double& rsum) {
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    d = p.x[j] - p.x[i];
    rsum = p.radius[i] + p.radius[j];
    dist2 = d.squaredNorm();
    return dist2 < rsum * rsum;
  }

  /// A pair that separated this step: the last half of the old force's work still counts.
  static ContactOutcome pair_opened(const ParticleState& p, const PairEntry& e, const Vec3& d, double* h,
                                    const ContactContext& ctx) {
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    ContactOutcome o;
    const Vec3 n = d.normalized();
    const Vec3 v_rel = p.v[i] - p.v[j] + (p.radius[i] * p.omega[i] + p.radius[j] * p.omega[j]).cross(n);
    apply_work(h, Vec3::Zero(), Vec3::Zero(), v_rel, ctx.dt, o);
    return o;
  }

  /// A touching pair: both laws, the force on i, the torques on both, the work.
  [[gnu::always_inline]] static ContactOutcome pair_contact(const ParticleState& p, const PairEntry& e, const Vec3& d,
                                                            double dist2, double rsum, double* h,
                                                            const ContactContext& ctx, ContactWatch& watch) {
    const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
    const double dt = ctx.dt;
    const double dist = std::sqrt(dist2);
    const Vec3 n = d * (1.0 / dist);
    ContactInput c;
    c.overlap = rsum - dist;
    const double arm_i = p.radius[i] - 0.5 * c.overlap, arm_j = p.radius[j] - 0.5 * c.overlap;
    const Vec3 v_rel = p.v[i] - p.v[j] + (arm_i * p.omega[i] + arm_j * p.omega[j]).cross(n);
    c.overlap_rate = v_rel.dot(n);
    c.normal = n;
    c.slip = v_rel - c.overlap_rate * n;
    c.radius = p.radius[i] * p.radius[j] / rsum;
    c.mass = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    if constexpr (Tangential::kNeedsSlipMass)
      c.slip_inverse_mass =
          p.inv_mass[i] + p.inv_mass[j] + arm_i * arm_i * p.inv_inertia[i] + arm_j * arm_j * p.inv_inertia[j];
    c.dt = dt;
    c.contact_radius = std::sqrt(c.radius * c.overlap);
    const MaterialPair& mp = (*ctx.pp_table)[static_cast<size_t>(p.material[i] * ctx.material_count + p.material[j])];
    const ContactForce f = evaluate_laws(c, mp, h);
    ContactOutcome o;
    o.force = f.normal + f.tangential;
    const Vec3 moment = n.cross(f.tangential);
    o.torque_i = arm_i * moment;
    o.torque_j = arm_j * moment;
    apply_work(h, f.normal, f.tangential, v_rel, dt, o);
    watch_overlap(c.overlap, std::min(p.radius[i], p.radius[j]), e.i, e.j, -1, ctx, watch);
    return o;
  }

  /// The serial pass: every pair in list order, applied at once; the work summed by block.
  [[gnu::flatten]] static void pairs(ParticleState& p, std::vector<PairEntry>& list, ContactStore& store,
                                     const ContactContext& ctx, ContactWork& work, ContactWatch& watch) {
    BlockWork block;
    int block_id = -1;
    for (PairEntry& e : list) {
      if (block_of(e.i) != block_id) {
        block.add_to(work.pp_normal, work.pp_tangential);
        block = BlockWork{};
        block.used = true;
        block_id = block_of(e.i);
      }
      Vec3 d;
      double dist2, rsum;
      if (!pair_touches(p, e, d, dist2, rsum)) {
        if (e.slot >= 0) {
          ContactOutcome o = pair_opened(p, e, d, store.slot(e.slot), ctx);
          if (!books_work(ctx, e.i)) o.work_normal = o.work_tangential = 0.0;
          close(o, e.slot, store, block.normal, block.tangential);
        }
        continue;
      }
      if (e.slot < 0) e.slot = store.allocate();
      ContactOutcome o = pair_contact(p, e, d, dist2, rsum, store.slot(e.slot), ctx, watch);
      if (!books_work(ctx, e.i)) o.work_normal = o.work_tangential = 0.0;
      const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
      p.force[i] += o.force;
      p.force[j] -= o.force;
      p.torque[i] += o.torque_i;
      p.torque[j] += o.torque_j;
      block.normal -= o.work_normal;
      block.tangential -= o.work_tangential;
    }
    block.add_to(work.pp_normal, work.pp_tangential);
  }

  /// The geometry of wall entries [first, last), all of one particle, facet duplicates dropped.
  static void wall_geometry(const ParticleState& p, const std::vector<WallEntry>& list, size_t first, size_t last,
                            const ContactContext& ctx, std::vector<WallContact>& geometry) {
    geometry.resize(last - first);
    for (size_t q = first; q < last; ++q) geometry[q - first] = entry_geometry(p, list[q], ctx);
    const size_t i = static_cast<size_t>(list[first].i);
    drop_facet_duplicates(p.x[i], p.radius[i], geometry);
  }

  /// The end of the run of entries of list[first]'s particle (a particle's entries are contiguous).
  static size_t particle_end(const std::vector<WallEntry>& list, size_t first) {
    size_t last = first;
    while (last < list.size() && list[last].i == list[first].i) ++last;
    return last;
  }

  /// Where wall entry e's particle meets its wall (facet duplicates aside).
  [[gnu::always_inline]] static WallContact entry_geometry(const ParticleState& p, const WallEntry& e,
                                                           const ContactContext& ctx) {
    const size_t i = static_cast<size_t>(e.i);
    const WallPrimitive& w = (*ctx.walls)[static_cast<size_t>(e.wall)];
    return wall_contact(w, p.x[i] - (*ctx.cavity_offset)[static_cast<size_t>(w.cavity)], p.radius[i]);
  }

  /// The serial pass: every wall entry in list order, applied at once; the work summed by block.
  [[gnu::flatten]] static void walls(ParticleState& p, std::vector<WallEntry>& list, ContactStore& store,
                                     const ContactContext& ctx, ContactWork& work, ContactWatch& watch) {
    BlockWork block;
    int block_id = -1;
    auto next_block = [&](int i) {
      if (block_of(i) == block_id) return;
      block.add_to(work.pw_normal, work.pw_tangential);
      block = BlockWork{};
      block.used = true;
      block_id = block_of(i);
    };
    if (!ctx.has_facets) {  // boxes and cylinders: every contact stands on its own
      for (WallEntry& e : list) {
        next_block(e.i);
        serial_wall(p, e, entry_geometry(p, e, ctx), store, ctx, block, watch);
      }
    } else {  // a particle's facets together: their duplicates are resolved first
      std::vector<WallContact>& geometry = wall_geometry_buffer();
      for (size_t first = 0; first < list.size();) {
        const size_t last = particle_end(list, first);
        next_block(list[first].i);
        wall_geometry(p, list, first, last, ctx, geometry);
        for (size_t q = first; q < last; ++q) serial_wall(p, list[q], geometry[q - first], store, ctx, block, watch);
        first = last;
      }
    }
    block.add_to(work.pw_normal, work.pw_tangential);
  }

  [[gnu::always_inline]] static void serial_wall(ParticleState& p, WallEntry& e, const WallContact& g,
                                                 ContactStore& store, const ContactContext& ctx, BlockWork& block,
                                                 ContactWatch& watch) {
    watch_escape(g, e, ctx, watch);
    if (g.overlap <= 0.0) {
      if (e.slot >= 0)
        close(wall_opened(p, e, g, store.slot(e.slot), ctx), e.slot, store, block.normal, block.tangential);
      return;
    }
    if (e.slot < 0) e.slot = store.allocate();
    const ContactOutcome o = wall_force(p, e, g, store.slot(e.slot), ctx, watch);
    const size_t i = static_cast<size_t>(e.i);
    p.force[i] += o.force;
    p.torque[i] += o.torque_i;
    const int cavity = (*ctx.walls)[static_cast<size_t>(e.wall)].cavity;
    (*ctx.cavity_force)[static_cast<size_t>(cavity)] -= o.force;
    if (ctx.reaction_log) ctx.reaction_log->push_back({cavity, o.force});
    block.normal -= o.work_normal;
    block.tangential -= o.work_tangential;
  }

  /// A sphere touching facets that share an edge or vertex is touched once: a contact whose closest
  /// point lies on a facet's boundary is dropped when another kept contact of the same sphere lies
  /// within a radius of it (a coplanar neighbour's face, or the same edge seen from the next facet).
  static void drop_facet_duplicates(const Vec3& x, double radius, std::vector<WallContact>& geometry) {
    bool any_boundary = false;
    for (const WallContact& g : geometry) any_boundary = any_boundary || (g.on_facet_boundary && g.overlap > 0.0);
    if (!any_boundary) return;
    auto point = [&](const WallContact& g) { return Vec3(x + g.normal * (radius - g.overlap)); };
    for (size_t a = 0; a < geometry.size(); ++a) {
      WallContact& g = geometry[a];
      if (!g.on_facet_boundary || g.overlap <= 0.0) continue;
      for (size_t b = 0; b < geometry.size(); ++b) {
        const WallContact& kept = geometry[b];
        if (b == a || kept.overlap <= 0.0) continue;
        // Faces inside win over boundaries; among boundaries the first one wins.
        if (kept.on_facet_boundary && b > a) continue;
        if ((point(kept) - point(g)).squaredNorm() < radius * radius) {
          g.overlap = 0.0;
          break;
        }
      }
    }
  }

  static std::vector<WallContact>& wall_geometry_buffer() {
    static thread_local std::vector<WallContact> buffer;
    return buffer;
  }

  /// A centre that crossed a flat or cylindrical wall has left its cavity (the first one is kept).
  [[gnu::always_inline]] static void watch_escape(const WallContact& g, const WallEntry& e, const ContactContext& ctx,
                                                  ContactWatch& watch) {
    if (g.depth < 0.0 && (*ctx.walls)[static_cast<size_t>(e.wall)].kind != WallKind::Triangle && watch.escaped < 0) {
      watch.escaped = e.i;
      watch.escaped_wall = e.wall;
    }
  }

  /// A wall contact that opened this step: the last half of the old force's work still counts.
  static ContactOutcome wall_opened(const ParticleState& p, const WallEntry& e, const WallContact& g, double* h,
                                    const ContactContext& ctx) {
    const size_t i = static_cast<size_t>(e.i);
    const Vec3& v_wall = (*ctx.cavity_velocity)[static_cast<size_t>((*ctx.walls)[static_cast<size_t>(e.wall)].cavity)];
    ContactOutcome o;
    const Vec3 v_rel = p.v[i] - v_wall + p.radius[i] * p.omega[i].cross(g.normal);
    apply_work(h, Vec3::Zero(), Vec3::Zero(), v_rel, ctx.dt, o);
    return o;
  }

  /// A touching wall contact: both laws, the force and torque on the particle, the work.
  [[gnu::always_inline]] static ContactOutcome wall_force(const ParticleState& p, const WallEntry& e,
                                                          const WallContact& g, double* h, const ContactContext& ctx,
                                                          ContactWatch& watch) {
    const size_t i = static_cast<size_t>(e.i);
    const WallPrimitive& w = (*ctx.walls)[static_cast<size_t>(e.wall)];
    const Vec3& v_wall = (*ctx.cavity_velocity)[static_cast<size_t>(w.cavity)];
    const Vec3& n = g.normal;
    ContactInput c;
    c.overlap = g.overlap;
    const double arm = p.radius[i] - c.overlap;  // a rigid wall does not deform: the particle takes it all
    const Vec3 v_rel = p.v[i] - v_wall + arm * p.omega[i].cross(n);
    c.overlap_rate = v_rel.dot(n);
    c.normal = n;
    c.slip = v_rel - c.overlap_rate * n;
    // Concave curvature enlarges the effective radius: R* = R Rc / (Rc - R).
    c.radius =
        g.curvature_radius > 0.0 ? p.radius[i] * g.curvature_radius / (g.curvature_radius - p.radius[i]) : p.radius[i];
    c.mass = p.mass[i];
    if constexpr (Tangential::kNeedsSlipMass) c.slip_inverse_mass = p.inv_mass[i] + arm * arm * p.inv_inertia[i];
    c.dt = ctx.dt;
    c.contact_radius = std::sqrt(c.radius * c.overlap);
    const MaterialPair& mp = (*ctx.pw_table)[static_cast<size_t>(p.material[i] * ctx.material_count + w.material)];
    const ContactForce f = evaluate_laws(c, mp, h);
    ContactOutcome o;
    o.force = f.normal + f.tangential;
    o.torque_i = arm * n.cross(f.tangential);
    apply_work(h, f.normal, f.tangential, v_rel, ctx.dt, o);
    watch_overlap(c.overlap, p.radius[i], e.i, -1, e.wall, ctx, watch);
    return o;
  }
};

}  // namespace pdamp
