// save_state / restore_state of the structure and the solver (solver/solver_state.h).
#include "solver/solver_state.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "solver/explicit_solver.h"
#include "solver/structure.h"

namespace pdamp {
namespace {

// The structural nodes' dynamic fields and where StructureState keeps each (the nodes are an
// array of structs; the state, like the file, one vector per field).
constexpr std::pair<std::vector<Vec3> StructureState::*, Vec3 StructuralNode::*> kNodeFields[] = {
    {&StructureState::u, &StructuralNode::u},
    {&StructureState::v, &StructuralNode::v},
    {&StructureState::v_half, &StructuralNode::v_half},
    {&StructureState::accel, &StructuralNode::accel},
    {&StructureState::force, &StructuralNode::force},
    {&StructureState::reaction, &StructuralNode::reaction},
    {&StructureState::constraint, &StructuralNode::constraint},
};

template <class State>
void check_sizes(const State& s, size_t n, const char* what) {
  const std::string field = field_of_other_size(s, n);
  if (!field.empty())
    throw RunError(std::string("restart: ") + what + " (" + field + ") do not match this model's " + std::to_string(n));
}

}  // namespace

void Structure::save_state(StructureState& s) const {
  s = StructureState{};
  for (const auto& [state_field, node_field] : kNodeFields)
    for (const StructuralNode& n : nodes) (s.*state_field).push_back(n.*node_field);
  s.last_external = last_external_;
  s.last_constraint = last_constraint_;
  s.last_dashpot = last_dashpot_;
  s.dashpot = energy_.dashpot;
  s.external = energy_.external;
}

void Structure::restore_state(const StructureState& s) {
  check_sizes(s, nodes.size(), "the structure's fields");
  for (const auto& [state_field, node_field] : kNodeFields)
    for (size_t k = 0; k < nodes.size(); ++k) nodes[k].*node_field = (s.*state_field)[k];
  last_external_ = s.last_external;
  last_constraint_ = s.last_constraint;
  last_dashpot_ = s.last_dashpot;
  energy_.dashpot = s.dashpot;
  energy_.external = s.external;
}

SolverState ExplicitSolver::save_state() const {
  SolverState s;
  s.time = time_;
  s.steps = steps_;
  s.dt = dt_;
  s.particles = particles_;
  structure_.save_state(s.structure);
  lists_.save_state(s.lists);
  store_.save_state(s.store);
  if (!placement_.ghost.empty()) {
    // This rank's own particles and the entries whose i it owns: each contact once over the ranks.
    // An entry's j may be a ghost, left out: the whole state (parallel/state_partition.h) finds
    // both sides by node id.
    std::vector<size_t> own;
    for (size_t k = 0; k < particles_.size(); ++k)
      if (!ghost(k)) own.push_back(k);
    s.particles.reorder(own);
    s.particles.resize(own.size());
    s.lists.pairs.erase(std::remove_if(s.lists.pairs.begin(), s.lists.pairs.end(),
                                       [&](const PairEntry& e) { return ghost(static_cast<size_t>(e.i)); }),
                        s.lists.pairs.end());
  }
  s.work = work_;
  s.particle_external = particle_external_;
  s.initial_stored = initial_stored_;
  s.energy_scale = energy_scale_;
  s.cavities = {cavity_offset_, cavity_velocity_, cavity_force_};
  s.reaction = reaction_;
  return s;
}

void ExplicitSolver::restore_state(const SolverState& s, const SlabPlacement& placement) {
  // An adaptive step (DTADAPT 1) is part of the state; a fixed one must be this model's.
  if (adaptive_step() ? !(s.dt > 0.0 && std::isfinite(s.dt)) : std::memcmp(&s.dt, &dt_, sizeof dt_) != 0)
    throw RunError("restart: the saved time step " + std::to_string(s.dt) + " is not this model's " +
                   std::to_string(dt_));
  const size_t n = particles_.size();
  check_sizes(s.particles, n, "the particles");
  check_sizes(s.cavities, cavity_offset_.size(), "the cavities");
  if (slabs_.active() ? placement.size() != n : placement.size() != 0)
    throw RunError("restart: the ranks' placement of the particles does not match them");
  if (s.reaction.size() != reaction_.size()) throw RunError("restart: the reactions do not match this model's nodes");
  if (s.lists.offset_at_build.size() != cavity_offset_.size())
    throw RunError("restart: the lists' cavity offsets do not match this model's cavities");
  for (const PairEntry& e : s.lists.pairs)
    if (e.i < 0 || e.j < 0 || static_cast<size_t>(e.i) >= n || static_cast<size_t>(e.j) >= n)
      throw RunError("restart: a neighbour pair names a particle that does not exist");
  for (const WallEntry& e : s.lists.walls)
    if (e.i < 0 || static_cast<size_t>(e.i) >= n || e.wall < 0 || static_cast<size_t>(e.wall) >= walls_.size())
      throw RunError("restart: a wall contact names a particle or wall that does not exist");
  for (size_t k = 0; k < n; ++k)
    if (s.particles.material[k] < 0 || s.particles.material[k] >= materials_.count() || s.particles.cavity[k] < 0 ||
        static_cast<size_t>(s.particles.cavity[k]) >= cavity_offset_.size())
      throw RunError("restart: particle " + std::to_string(s.particles.node_id[k]) + " names material index " +
                     std::to_string(s.particles.material[k]) + " and cavity index " +
                     std::to_string(s.particles.cavity[k]) + ", of " + std::to_string(materials_.count()) + " and " +
                     std::to_string(cavity_offset_.size()));

  if (adaptive_step()) {
    set_step(s.dt);
    rung_ = ladder_.rung_of_step(s.dt);
  }
  structure_.restore_state(s.structure);
  store_.restore_state(s.store);
  lists_.restore_state(s.lists);
  time_ = s.time;
  steps_ = s.steps;
  particles_ = s.particles;
  work_ = s.work;
  particle_external_ = s.particle_external;
  initial_stored_ = s.initial_stored;
  energy_scale_ = s.energy_scale;
  cavity_offset_ = s.cavities.offset;
  cavity_velocity_ = s.cavities.velocity;
  cavity_force_ = s.cavities.force;
  reaction_ = s.reaction;
  placement_ = placement;
  index_particles();
  if (slabs_.active()) slabs_.plan_refresh(particles_, placement_, lists_);
  watch_ = ContactWatch{};
  choose_contact_threads();
}

void ExplicitSolver::take_cavities(RankShare share, const SolverState& part, const SlabPlacement& placement) {
  share_ = std::move(share);
  share_structure();
  slabs_ = CavitySlabs(share_);
  context_.reaction_log = slabs_.active() ? &reaction_log_ : nullptr;
  particles_.resize(part.particles.size());  // restore_state checks the part against this count
  restore_state(part, placement);
}

std::vector<long long> ExplicitSolver::entries_per_cavity() const {
  std::vector<long long> entries(cavity_offset_.size(), 0);
  for (const PairEntry& e : lists_.pairs)
    if (!ghost(static_cast<size_t>(e.i))) ++entries[static_cast<size_t>(particles_.cavity[static_cast<size_t>(e.i)])];
  for (const WallEntry& e : lists_.walls) ++entries[static_cast<size_t>(particles_.cavity[static_cast<size_t>(e.i)])];
  return entries;
}

}  // namespace pdamp
