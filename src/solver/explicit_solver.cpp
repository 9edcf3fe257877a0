#include "solver/explicit_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "core/sphere.h"
#include "solver/run_failures.h"

namespace pdamp {
namespace {

/// body(t, first, end) for each thread t on its run of particles (PassBuffers::particle_run: the
/// contact pass's runs), or once over all particles on one thread.
template <class Body>
void on_particle_runs(int threads, const PassBuffers& runs, size_t n, Body&& body) {
  if (threads == 1) {
    body(0, size_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const auto [first, end] = runs.particle_run(omp_get_thread_num(), omp_get_num_threads());
    body(omp_get_thread_num(), first, end);
  }
}

}  // namespace

ExplicitSolver::ExplicitSolver(const Model& model, const TimeStepChoice& step, const ThreadPlan& threads,
                               RankShare share)
    : model_(&model),
      share_(std::move(share)),
      slabs_(share_),
      dt_(step.dt),
      body_(model.gravity, model.centrifugal),
      laws_(select_contact_laws(model)),
      materials_(build_material_table(model, laws_, step.dt)),
      structure_(model, body_),
      store_(laws_.stride),
      threads_(std::max(1, threads.threads)),
      loop_threads_(threads.every_phase || model.particles.size() >= kThreadedLoopsFromParticles ? threads_ : 1),
      thread_every_phase_(threads.every_phase),
      ladder_(model.controls.adaptive_step ? step_ladder(model, step) : StepLadder{}),
      rung_(kLadderStart),
      pass_buffers_(threads_) {
  // The whole model's particles decide the skin, the grid's cells and the initial positions; this
  // rank holds those of its cavities (all of them in a serial run), and a share of each split
  // cavity's in model order, which the first list build deals out by slab.
  std::unordered_map<int, int> cavity_index;
  for (size_t c = 0; c < model.cavities.size(); ++c) cavity_index[model.cavities[c].id] = static_cast<int>(c);
  std::vector<int> model_cavity(model.particles.size());
  std::vector<long long> in_cavity(model.particles.size()), cavity_count(model.cavities.size(), 0);
  double d_sum = 0.0;
  for (size_t m = 0; m < model.particles.size(); ++m) {
    model_cavity[m] = cavity_index.at(model.particles[m].cavity);
    in_cavity[m] = cavity_count[static_cast<size_t>(model_cavity[m])]++;
    d_sum += 2.0 * model.particles[m].radius;
    r_max_ = std::max(r_max_, model.particles[m].radius);
  }
  const long long ranks = share_.link ? share_.link->ranks() : 1;
  auto loads = [&](size_t m) {
    const int c = model_cavity[m];
    if (!share_.splits(c)) return share_.holds(c);
    const long long count = cavity_count[static_cast<size_t>(c)];
    return in_cavity[m] >= count * share_.rank / ranks && in_cavity[m] < count * (share_.rank + 1) / ranks;
  };
  size_t n = 0;
  for (size_t m = 0; m < model.particles.size(); ++m) n += loads(m) ? 1 : 0;
  particles_.resize(n);
  if (slabs_.active()) placement_.own_all(n, share_.rank);
  for (size_t m = 0, k = 0; m < model.particles.size(); ++m) {
    if (!loads(m)) continue;
    if (slabs_.active() && share_.splits(model_cavity[m])) placement_.key[k] = in_cavity[m];
    const ParticleSphere& s = model.particles[m];
    const Material& mat = model.part_material(s.part);
    particles_.node_id[k] = s.node;
    particles_.x[k] = s.position;
    particles_.radius[k] = s.radius;
    particles_.mass[k] = sphere_mass(mat.density, s.radius);
    particles_.inv_mass[k] = 1.0 / particles_.mass[k];
    particles_.inv_inertia[k] = 1.0 / sphere_inertia(particles_.mass[k], s.radius);
    particles_.material[k] = materials_.index_of(mat.id);
    particles_.cavity[k] = model_cavity[m];
    index_of_node_[s.node] = static_cast<int>(k);
    ++k;
  }
  for (const InitialVelocity& v : model.initial_velocities) {
    const int k = particle_index(v.node);
    if (k < 0) continue;  // a structural node's, set by Structure
    particles_.v[static_cast<size_t>(k)] = v.velocity;
    particles_.omega[static_cast<size_t>(k)] = v.angular_velocity;
  }
  // The default skin: 0.3 mean diameters (the peers' benchmarks use 0.31 d).
  const size_t all = model.particles.size();
  skin_ = model.controls.skin > 0.0 ? model.controls.skin : (all > 0 ? 0.3 * d_sum / static_cast<double>(all) : 0.0);

  share_structure();
  walls_ = build_walls(model, materials_.ids);
  for (const WallPrimitive& w : walls_) has_facets_ = has_facets_ || w.kind == WallKind::Triangle;
  for (const Cavity& c : model.cavities) cavity_master_.push_back(structure_.index_of(c.master_node));
  cavity_offset_.assign(model.cavities.size(), Vec3::Zero());
  cavity_velocity_.assign(model.cavities.size(), Vec3::Zero());
  cavity_force_.assign(model.cavities.size(), Vec3::Zero());
  reaction_.assign(structure_.nodes.size(), Vec3::Zero());
  context_.pp_table = &materials_.particle_particle;
  context_.pw_table = &materials_.particle_wall;
  context_.material_count = materials_.count();
  context_.walls = &walls_;
  context_.cavity_offset = &cavity_offset_;
  context_.cavity_velocity = &cavity_velocity_;
  context_.cavity_force = &cavity_force_;
  context_.overlap_limit = kOverlapLimit;
  context_.has_facets = has_facets_;
  update_cavities();
  // A structure that starts displaced (*INITIAL_DISPLACEMENT_NODE) carries its cavities, and the
  // particles in them, along: the deck places particles in the cavities as defined.
  for (size_t k = 0; k < n; ++k) particles_.x[k] += cavity_offset_[static_cast<size_t>(particles_.cavity[k])];
  for (size_t m = 0; m < model.particles.size(); ++m)
    x0_[model.particles[m].node] = model.particles[m].position + cavity_offset_[static_cast<size_t>(model_cavity[m])];

  for (size_t k = 0; k < n; ++k) particles_.body_potential0[k] = particles_.mass[k] * body_.potential(particles_.x[k]);
  if (slabs_.active()) context_.reaction_log = &reaction_log_;
  particle_loads_ = body_.has_coriolis();
  for (const SineLoad& l : model.sine_loads) particle_loads_ = particle_loads_ || structure_.index_of(l.node) < 0;
  for (const SweepLoad& l : model.sweep_loads) particle_loads_ = particle_loads_ || structure_.index_of(l.node) < 0;
  for (const CurveLoad& l : model.curve_loads) particle_loads_ = particle_loads_ || structure_.index_of(l.node) < 0;

  timer_.start();
  rebuild_lists();
  // Forces at t = 0, without charging work to the contacts (nothing has moved yet).
  compute_forces(0.0);
  timer_.reset();
  // Contacts present at the start (a settled bed) hold elastic energy that no step has put there:
  // count it as absorbed already, so that the dissipation starts at zero.
  // Over ranks the ledger is the sum of every rank's work: rank 0 alone carries the whole start.
  const EnergyLedger start = energy();
  if (share_.rank == 0) {
    work_.pp_normal = -start.e_pp_normal, work_.pp_tangential = -start.e_pp_friction;
    work_.pw_normal = -start.e_pw_normal, work_.pw_tangential = -start.e_pw_friction;
  }
  initial_stored_ = energy().stored();
}

int ExplicitSolver::particle_index(int node_id) const {
  const auto it = index_of_node_.find(node_id);
  return it == index_of_node_.end() ? -1 : it->second;
}

bool ExplicitSolver::finished() const {
  const Controls& c = model_->controls;
  if (c.end_cycle > 0 && steps_ >= c.end_cycle) return true;
  return time_ >= c.end_time - 0.5 * dt_;
}

void ExplicitSolver::update_cavities() {
  for (size_t c = 0; c < cavity_master_.size(); ++c) {
    const StructuralNode& node = structure_.nodes[static_cast<size_t>(cavity_master_[c])];
    cavity_offset_[c] = node.u;
    cavity_velocity_[c] = node.v_half;
  }
}

void ExplicitSolver::share_structure() {
  if (!structure_split()) {
    structure_.compute_only({});
    return;
  }
  if (share_.node_owner.size() != structure_.nodes.size())
    throw RunError("the ranks' split of the structure names " + std::to_string(share_.node_owner.size()) +
                   " nodes, the structure has " + std::to_string(structure_.nodes.size()));
  std::vector<std::uint8_t> mine(structure_.nodes.size());
  for (size_t k = 0; k < mine.size(); ++k) mine[k] = share_.node_owner[k] == share_.rank ? 1 : 0;
  structure_.compute_only(std::move(mine));
}

void ExplicitSolver::share_node_accelerations() {
  std::vector<unsigned char> mine;
  auto put = [&mine](const Vec3& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    mine.insert(mine.end(), b, b + sizeof(Vec3));
  };
  for (size_t k = 0; k < structure_.nodes.size(); ++k)
    if (share_.node_owner[k] == share_.rank) put(structure_.nodes[k].accel);
  std::vector<size_t> sizes(static_cast<size_t>(share_.link->ranks()), 0);
  for (const int r : share_.node_owner) sizes.at(static_cast<size_t>(r)) += sizeof(Vec3);
  const RankMessages all = share_.link->all_gather_known(mine, sizes);
  std::vector<size_t> at(all.size(), 0);
  for (size_t k = 0; k < structure_.nodes.size(); ++k) {
    const size_t r = static_cast<size_t>(share_.node_owner[k]);
    if (r >= all.size() || at[r] + sizeof(Vec3) > all[r].size())
      throw RunError("rank " + std::to_string(r) + " sent fewer node accelerations than it computes");
    std::memcpy(structure_.nodes[k].accel.data(), all[r].data() + at[r], sizeof(Vec3));
    at[r] += sizeof(Vec3);
  }
}

void ExplicitSolver::index_particles() {
  index_of_node_.clear();
  for (size_t k = 0; k < particles_.size(); ++k)
    if (!ghost(k)) index_of_node_[particles_.node_id[k]] = static_cast<int>(k);
  context_.ghost = placement_.ghost.empty() ? nullptr : placement_.ghost.data();
}

void ExplicitSolver::rebuild_lists() {
  // Keep neighbours close in memory: sort the particles by grid cell before listing them. A split
  // cavity's particles are first dealt to the ranks by the whole cavity's grid.
  const double cell = 2.0 * r_max_ + skin_;
  if (slabs_.active()) slabs_.deal(particles_, placement_, lists_, store_, cell);
  const std::vector<size_t> order = spatial_order(particles_, cell, slabs_.active() ? &placement_.key : nullptr);
  particles_.reorder(order);
  if (slabs_.active()) placement_.reorder(order);
  index_particles();
  lists_.build(particles_, walls_, cavity_offset_, skin_, store_, context_.ghost ? &placement_.ghost : nullptr);
  if (slabs_.active()) slabs_.plan_refresh(particles_, placement_, lists_);
  choose_contact_threads();
  adapt_step();
  // A centre outside a faceted cavity has left it (flat and cylindrical walls are checked in every
  // force pass, which runs on these lists right after).
  for (size_t k = 0; k < particles_.size(); ++k) {
    if (ghost(k)) continue;  // its owner checks it
    const Cavity& cavity = model_->cavities[static_cast<size_t>(particles_.cavity[k])];
    if (cavity.kind == CavityKind::Shell && watch_.escaped < 0 &&
        !cavity.holds_sphere(particles_.x[k] - cavity_offset_[static_cast<size_t>(particles_.cavity[k])], 0.0, 0.0)) {
      watch_.escaped = static_cast<int>(k);
      watch_.escaped_wall = -1 - particles_.cavity[k];
    }
  }
}

void ExplicitSolver::adapt_step() {
  if (ladder_.speeds.empty()) return;
  // Only listed pairs and walls can meet before the next build: their relative speeds are the
  // impact speeds the run can have until then.
  const ParticleState& p = particles_;
  double fastest2 = 0.0;
  for (const PairEntry& e : lists_.pairs)
    fastest2 = std::max(fastest2, (p.v[static_cast<size_t>(e.i)] - p.v[static_cast<size_t>(e.j)]).squaredNorm());
  for (const WallEntry& e : lists_.walls) {
    const size_t cavity = static_cast<size_t>(walls_[static_cast<size_t>(e.wall)].cavity);
    fastest2 = std::max(fastest2, (p.v[static_cast<size_t>(e.i)] - cavity_velocity_[cavity]).squaredNorm());
  }
  fastest2 = max_or_fail(fastest2, nullptr);
  StepChange change;
  change.measured_speed = std::sqrt(fastest2);
  const int rung = ladder_.rung_for(model_->controls.speed_margin * change.measured_speed);
  // Faster: the step shrinks at once. Slower: it grows only when the speed has dropped two rungs,
  // so that a speed near a rung's edge does not flip the step at every build.
  if (rung < rung_ && rung > rung_ - 2) return;
  rung_ = rung;
  const double dt = ladder_.steps[static_cast<size_t>(rung)];
  change.rung_speed = ladder_.speeds[static_cast<size_t>(rung)];
  if (dt == dt_) return;
  change.time = time_;
  change.step = steps_;
  change.from = dt_;
  change.to = dt;
  step_changes_.push_back(change);
  set_step(dt);
}

void ExplicitSolver::set_step(double dt) {
  dt_ = dt;
  materials_ = build_material_table(*model_, laws_, dt_);
}

void ExplicitSolver::choose_contact_threads() {
  const size_t entries = lists_.pairs.size() + lists_.walls.size();
  // Touching pairs are where the pass's work is (a dense bed of 1 000 has 2 300 in 5 000 entries;
  // a settling one of 1 000, almost none): count them only when the entries alone do not decide.
  size_t touching = 0;
  if (threads_ > 1 && entries < kThreadedContactsFromEntries)
    for (const PairEntry& e : lists_.pairs) {
      const size_t i = static_cast<size_t>(e.i), j = static_cast<size_t>(e.j);
      const double reach = particles_.radius[i] + particles_.radius[j];
      touching += (particles_.x[j] - particles_.x[i]).squaredNorm() < reach * reach ? 1 : 0;
    }
  const bool enough = entries >= kThreadedContactsFromEntries || touching >= kThreadedContactsFromTouching;
  contact_threads_ = thread_every_phase_ || enough ? threads_ : 1;
  // The threaded pass and the threaded particle loops (their runs) read the index; nothing else.
  if (contact_threads_ > 1 || loop_threads_ > 1) pass_buffers_.index(lists_, particles_.size());
}

void ExplicitSolver::compute_forces(double dt_for_work) {
  ParticleState& p = particles_;
  const size_t n = p.size();
  std::vector<Vec3>& applied = applied_scratch_;
  if (particle_loads_) {
    applied.assign(n, Vec3::Zero());
    // Coriolis sees the predicted full-step velocity v(n+1/2) + dt/2 a(n), as the structure's
    // velocity-dependent forces do; the lagged half-step velocity would feed energy in.
    if (body_.has_coriolis())
      for (size_t k = 0; k < n; ++k)
        applied[k] = p.mass[k] * body_.coriolis(p.v[k] + 0.5 * dt_for_work * p.inv_mass[k] * p.force[k]);
  }
  // Clear forces, starting from the body loads.
  on_particle_runs(loop_threads_, pass_buffers_, n, [&](int, size_t first, size_t end) {
    for (size_t k = first; k < end; ++k) {
      p.force[k] = p.mass[k] * body_.acceleration(p.x[k]);
      p.torque[k].setZero();
    }
  });
  timer_.mark(Phase::ClearForces);

  for (Vec3& f : cavity_force_) f.setZero();
  reaction_log_.clear();
  context_.dt = dt_for_work;
  watch_.worst_overlap = 0.0;
  if (contact_threads_ > 1) {
    laws_.threaded(p, lists_, store_, context_, work_, watch_, pass_buffers_);
  } else {
    laws_.pairs(p, lists_.pairs, store_, context_, work_, watch_);
    laws_.walls(p, lists_.walls, store_, context_, work_, watch_);
  }
  // A run over ranks: every rank steps the structure, from every cavity's force (summed in the
  // serial order from every wall force when a cavity is split).
  if (slabs_.active())
    slabs_.share_reactions(reaction_log_, cavity_force_);
  else if (share_.link)
    share_.link->share_cavity_forces(cavity_force_, share_.cavity_owner);
  timer_.mark(Phase::Contacts);

  for (Vec3& r : reaction_) r.setZero();
  for (size_t c = 0; c < cavity_master_.size(); ++c)
    reaction_[static_cast<size_t>(cavity_master_[c])] += cavity_force_[c];
  structure_.compute_forces(time_, dt_, dt_for_work, reaction_, [&](int node, int dof, double f) {
    const int k = particle_index(node);
    if (k >= 0) applied[static_cast<size_t>(k)][dof] += f;
  });
  if (structure_split()) share_node_accelerations();
  if (particle_loads_) {
    for (size_t k = 0; k < n; ++k) {
      p.force[k] += applied[k];
      if (!ghost(k)) particle_external_ += 0.5 * dt_for_work * (p.applied[k] + applied[k]).dot(p.v[k]);
    }
    p.applied.swap(applied);
  }
  timer_.mark(Phase::Structure);
}

// The step, in its fixed phase order (architecture.md).
void ExplicitSolver::step() {
  timer_.start();
  const double max_move = kick_and_drift(dt_);
  if (slabs_.active()) slabs_.refresh(particles_);  // the ghosts where their owners moved them
  timer_.mark(Phase::Integrate);
  update_cavities();
  timer_.mark(Phase::Cavities);
  if (lists_.needs_rebuild(cavity_offset_, skin_, max_move)) rebuild_lists();
  timer_.mark(Phase::Neighbours);
  compute_forces(dt_);  // marks ClearForces, Contacts and Structure
  kick(0.5 * dt_);
  structure_.end_step(dt_);
  timer_.mark(Phase::Velocities);
  check_failures();
  if (steps_ % kEnergyCheckSteps == 0) check_energy_growth();
  timer_.mark(Phase::Checks);
}

double ExplicitSolver::kick_and_drift(double dt) {
  ParticleState& p = particles_;
  const double half = 0.5 * dt;
  // Half kick and drift; track how far anything moved since the lists were built.
  std::vector<double>& run_move2 = run_scratch_;  // per thread: a largest move is a largest move in any order
  run_move2.assign(static_cast<size_t>(loop_threads_), 0.0);
  on_particle_runs(loop_threads_, pass_buffers_, p.size(), [&](int t, size_t first, size_t end) {
    double max_move2 = 0.0;
    bool finite = true;
    const std::uint8_t* ghost = context_.ghost;  // a ghost moves where its owner moves it
    for (size_t k = first; k < end; ++k) {
      if (ghost && ghost[k]) continue;
      p.v[k] += half * p.inv_mass[k] * p.force[k];
      p.omega[k] += half * p.inv_inertia[k] * p.torque[k];
      p.x[k] += dt * p.v[k];
      const double moved2 = (p.x[k] - p.x_at_build[k]).squaredNorm();
      finite = finite && std::isfinite(moved2);
      max_move2 = std::max(max_move2, moved2);
    }
    run_move2[static_cast<size_t>(t)] = finite ? max_move2 : INFINITY;
  });
  double max_move2 = 0.0;
  for (double m : run_move2) max_move2 = std::max(max_move2, m);
  const bool finite = std::isfinite(max_move2);
  structure_.begin_step(time_, dt);
  time_ += dt;
  ++steps_;
  std::string failure;
  if (!finite)
    for (size_t k = 0; k < p.size() && failure.empty(); ++k)
      if (!ghost(k) && !p.x[k].allFinite()) failure = at_step(time_, steps_, not_finite_message(p.node_id[k]));
  return std::sqrt(max_or_fail(max_move2, failure.empty() ? nullptr : &failure));
}

void ExplicitSolver::kick(double half) {
  ParticleState& p = particles_;
  on_particle_runs(loop_threads_, pass_buffers_, p.size(), [&](int, size_t first, size_t end) {
    for (size_t k = first; k < end; ++k) {
      p.v[k] += half * p.inv_mass[k] * p.force[k];
      p.omega[k] += half * p.inv_inertia[k] * p.torque[k];
    }
  });
}

double ExplicitSolver::max_or_fail(double value, const std::string* failure) {
  if (share_.link) return share_.link->max_or_fail(value, failure);
  if (failure) throw RunError(*failure);
  return value;
}

void ExplicitSolver::check_failures() {
  std::string failure;
  const ParticleState& p = particles_;
  auto node = [&](int k) { return p.node_id[static_cast<size_t>(k)]; };
  auto cavity_id = [&](int cavity) { return model_->cavities[static_cast<size_t>(cavity)].id; };
  auto wall_cavity = [&](int wall) { return walls_[static_cast<size_t>(wall)].cavity; };
  if (watch_.escaped >= 0) {
    // A negative wall names a faceted cavity, -1 - its index (found at the rebuild).
    const int cavity = watch_.escaped_wall >= 0 ? wall_cavity(watch_.escaped_wall) : -1 - watch_.escaped_wall;
    failure = at_step(time_, steps_, escape_message(node(watch_.escaped), cavity_id(cavity)));
  } else if (watch_.worst_overlap > kOverlapLimit) {
    const int partner = watch_.worst_j >= 0 ? node(watch_.worst_j) : -1;
    const int cavity = watch_.worst_j >= 0 ? -1 : cavity_id(wall_cavity(watch_.worst_wall));
    failure = at_step(time_, steps_,
                      overlap_message(node(watch_.worst_i), partner, cavity, watch_.worst_overlap, kOverlapLimit));
  }
  if (share_.link)
    share_.link->end_step(failure.empty() ? nullptr : &failure);
  else if (!failure.empty())
    throw RunError(failure);
}

void ExplicitSolver::check_energy_growth() {
  const EnergyLedger e = energy();
  // The largest term so far, not now: an oscillation passes through states where every term is
  // near zero. Restart files keep it, so a restarted run stops where the uninterrupted one would.
  energy_scale_ = std::max(energy_scale_, std::abs(e.initial_stored));
  for (double term : {e.ke_particles, e.ke_structure, e.pe_springs, e.pe_contact, e.pe_body, e.w_external, e.e_dashpot,
                      e.e_pp_normal, e.e_pp_friction, e.e_pw_normal, e.e_pw_friction})
    energy_scale_ = std::max(energy_scale_, std::abs(term));
  const double created = -e.balance();
  if (!std::isfinite(created) || !(created <= kEnergyGrowthLimit * energy_scale_))
    throw RunError(at_step(time_, steps_, energy_growth_message(created, energy_scale_, kEnergyGrowthLimit)));
}

namespace {

/// The ledger's sums over this rank's particles and contacts, in the order sum_in_rank_order adds them.
enum ParticleSum {
  kKinetic,
  kBody,
  kHeldPpNormal,
  kHeldPpTangential,
  kHeldPwNormal,
  kHeldPwTangential,
  kWorkPpNormal,
  kWorkPpTangential,
  kWorkPwNormal,
  kWorkPwTangential,
  kParticleExternal,
  kStructureExternal,  // the work of loads and dashpots on the nodes a rank computes
  kStructureDashpot,
  kParticleSums
};

}  // namespace

EnergyLedger ExplicitSolver::energy() const {
  std::vector<double> sums(kParticleSums, 0.0);
  const ParticleState& p = particles_;
  for (size_t k = 0; k < p.size(); ++k) {
    if (ghost(k)) continue;
    sums[kKinetic] += 0.5 * p.mass[k] * p.v[k].squaredNorm() + 0.5 / p.inv_inertia[k] * p.omega[k].squaredNorm();
    sums[kBody] += p.mass[k] * body_.potential(p.x[k]) - p.body_potential0[k];
  }
  // Elastic energy now held in the contacts, split like the dissipation.
  for (const PairEntry& c : lists_.pairs)
    if (c.slot >= 0 && !ghost(static_cast<size_t>(c.i))) {  // i's owner books a pair across ranks
      sums[kHeldPpNormal] += store_.slot(c.slot)[HistorySlot::kNormalEnergy];
      sums[kHeldPpTangential] += store_.slot(c.slot)[HistorySlot::kTangentialEnergy];
    }
  for (const WallEntry& c : lists_.walls)
    if (c.slot >= 0) {
      sums[kHeldPwNormal] += store_.slot(c.slot)[HistorySlot::kNormalEnergy];
      sums[kHeldPwTangential] += store_.slot(c.slot)[HistorySlot::kTangentialEnergy];
    }
  sums[kWorkPpNormal] = work_.pp_normal;
  sums[kWorkPpTangential] = work_.pp_tangential;
  sums[kWorkPwNormal] = work_.pw_normal;
  sums[kWorkPwTangential] = work_.pw_tangential;
  sums[kParticleExternal] = particle_external_;
  // A structure every rank computes whole is rank 0's alone in the sum; a split one is every rank's.
  const bool structure_here = structure_split() || share_.rank == 0;
  sums[kStructureExternal] = structure_here ? structure_.energy().external : 0.0;
  sums[kStructureDashpot] = structure_here ? structure_.energy().dashpot : 0.0;
  if (share_.link) sums = share_.link->sum_in_rank_order(sums);

  EnergyLedger e;
  e.ke_particles = sums[kKinetic];
  e.ke_structure = structure_.kinetic_energy();
  e.pe_springs = structure_.spring_energy();
  e.pe_body = sums[kBody] + structure_.body_potential();
  const double pp_n = sums[kHeldPpNormal], pp_t = sums[kHeldPpTangential];
  const double pw_n = sums[kHeldPwNormal], pw_t = sums[kHeldPwTangential];
  e.pe_contact = pp_n + pp_t + pw_n + pw_t;
  e.w_external = sums[kStructureExternal] + sums[kParticleExternal];
  e.e_dashpot = sums[kStructureDashpot];
  e.e_pp_normal = sums[kWorkPpNormal] - pp_n;
  e.e_pp_friction = sums[kWorkPpTangential] - pp_t;
  e.e_pw_normal = sums[kWorkPwNormal] - pw_n;
  e.e_pw_friction = sums[kWorkPwTangential] - pw_t;
  e.initial_stored = initial_stored_;
  return e;
}

}  // namespace pdamp
