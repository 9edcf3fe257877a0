#pragma once
// What the writers and the log may see of a run: its state, read-only. The solver is one; the
// writers never see the solver itself, so nothing in io/ can step it or change its state.
#include <cstddef>
#include <vector>

#include "core/phase_timer.h"
#include "core/vec3.h"
#include "model/model.h"
#include "solver/energy_ledger.h"
#include "solver/solver_state.h"
#include "solver/structure.h"
#include "state/particle_state.h"

namespace pdamp {

class RunView {
 public:
  virtual ~RunView() = default;

  virtual const Model& model() const = 0;
  virtual double time() const = 0;
  virtual long long steps() const = 0;
  virtual double dt() const = 0;
  virtual const ParticleState& particles() const = 0;
  virtual const Structure& structure() const = 0;
  /// The particles' force on each cavity at the last step.
  virtual const std::vector<Vec3>& cavity_force() const = 0;
  /// The ledger now (sums the stored contact energy: call at output times, not every step).
  virtual EnergyLedger energy() const = 0;
  virtual const PhaseTimer& timer() const = 0;
  virtual long long neighbour_builds() const = 0;
  virtual size_t active_contacts() const = 0;
  /// Entries of the neighbour lists now: particle pairs and particle-wall candidates.
  virtual size_t listed_pairs() const = 0;
  virtual size_t listed_walls() const = 0;
  /// The complete dynamic state, for a restart file.
  virtual SolverState save_state() const = 0;
  /// Index of the particle on node `id`, or -1.
  virtual int particle_index(int node_id) const = 0;
  /// Initial position of particle node `id`.
  virtual const Vec3& initial_position(int node_id) const = 0;
};

}  // namespace pdamp
