#pragma once
// The complete dynamic state of a run, as plain vectors and scalars: what a restart file holds.
// Restoring it into a solver built from the same model continues the run bit for bit. What the
// constructor derives from the model alone (materials, walls, dt, x0, ...) is not part of it.
// Each struct lists its fields once (core/field_list.h); the restart file names its datasets so.
#include <vector>

#include "contact/contact_store.h"
#include "contact/force_kernel.h"
#include "contact/neighbour_lists.h"
#include "core/field_list.h"
#include "core/vec3.h"
#include "state/particle_state.h"

namespace pdamp {

/// Structure: the nodes' dynamic fields (in node order) and the trapezoidal-work memory.
struct StructureState {
  std::vector<Vec3> u, v, v_half, accel, force, reaction, constraint;
  std::vector<Vec3> last_external, last_constraint, last_dashpot;
  double dashpot = 0.0, external = 0.0;  // StructureEnergy

  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("u", s.u);
    visit("v", s.v);
    visit("v_half", s.v_half);
    visit("accel", s.accel);
    visit("force", s.force);
    visit("reaction", s.reaction);
    visit("constraint", s.constraint);
    visit("last_external", s.last_external);
    visit("last_constraint", s.last_constraint);
    visit("last_dashpot", s.last_dashpot);
    visit("dashpot", s.dashpot);
    visit("external", s.external);
  }
};

/// Cavities: where each one is (its master node's translation), how fast its walls move and the
/// particles' force on it at the last step.
struct CavityState {
  std::vector<Vec3> offset, velocity, force;

  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("cavity_offset", s.offset);
    visit("cavity_velocity", s.velocity);
    visit("cavity_force", s.force);
  }
};

struct SolverState {
  double time = 0.0;
  long long steps = 0;
  double dt = 0.0;   ///< checked on restore, not set
  ContactWork work;  ///< work done on the contacts so far
  double particle_external = 0.0;
  double initial_stored = 0.0;
  double energy_scale = 0.0;   ///< the ledger's largest term seen at the energy checks (0: not recorded)
  std::vector<Vec3> reaction;  ///< the cavities' forces summed on each structural node
  ParticleState particles;     ///< every field, in the current (reordered) particle order
  StructureState structure;
  CavityState cavities;
  NeighbourListsState lists;
  ContactStoreState store;

  /// The run's own values; the parts above list theirs.
  template <class Self, class Visit>
  static void fields(Self& s, Visit&& visit) {
    visit("time", s.time);
    visit("steps", s.steps);
    visit("dt", s.dt);
    visit("work", s.work);
    visit("particle_external", s.particle_external);
    visit("initial_stored", s.initial_stored);
    visit("energy_scale", s.energy_scale);
    visit("reaction", s.reaction);
  }
};

}  // namespace pdamp
