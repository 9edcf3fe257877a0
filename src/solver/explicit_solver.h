#pragma once
// The explicit loop: velocity Verlet for particles (translation and rotation) and structure, with a
// fixed, named phase order per step (architecture.md), each phase timed. step() reads as that order;
// what the phases do lives in the functions it calls, the failure messages in run_failures.h.
#include <string>
#include <unordered_map>
#include <vector>

#include "contact/contact_laws.h"
#include "contact/contact_store.h"
#include "contact/material_table.h"
#include "contact/neighbour_lists.h"
#include "contact/walls.h"
#include "model/model.h"
#include "solver/body_loads.h"
#include "solver/cavity_slabs.h"
#include "solver/energy_ledger.h"
#include "solver/rank_link.h"
#include "solver/run_view.h"
#include "solver/solver_state.h"
#include "solver/structure.h"
#include "solver/time_step.h"

namespace pdamp {

/// Overlap (fraction of the smaller radius) beyond which a run stops: the step is too large.
constexpr double kOverlapLimit = 0.05;
/// Energy created (the ledger's -e_balance), as a fraction of the largest ledger term seen at the
/// checks so far, beyond which a run stops: more energy from nothing than the run ever held in any
/// one form. Sound runs at the automatic step stay below 1e-4 (the regression decks: 5e-5 at most);
/// a fixed step of omega dt on the stiffest spring gives (omega dt / 2)^2, below 1 exactly while the
/// central difference is stable (omega dt < 2), and the energy runs away past it. Checked every
/// kEnergyCheckSteps steps; a ledger no longer finite stops the run at once.
constexpr double kEnergyGrowthLimit = 1.0;
constexpr long long kEnergyCheckSteps = 100;  // an unstable step grows the energy x 3 or more a step

/// Each phase runs on the threads asked only when it has enough work: below these sizes the
/// threads' start and merge cost more than they save (measured, docs/benchmarks.md). The results
/// are the same bits either way.
constexpr size_t kThreadedLoopsFromParticles = 4000;    ///< integration and force clearing
constexpr size_t kThreadedContactsFromEntries = 8000;   ///< the contact pass: pair and wall list entries,
constexpr size_t kThreadedContactsFromTouching = 1000;  ///< or pairs touching at the list build

/// The threads a run may use.
struct ThreadPlan {
  int threads = 1;
  bool every_phase = false;  ///< thread every phase whatever its size (for tests and measurements)
};

/// A change of the adaptive step (DTADAPT 1), at a list build.
struct StepChange {
  double time = 0.0;
  long long step = 0;
  double from = 0.0, to = 0.0;  ///< the step before and after
  double measured_speed = 0.0;  ///< the largest relative speed of a listed pair or wall contact
  double rung_speed = 0.0;      ///< the ladder's speed whose step was taken (>= measured x VMARGIN)
};

class ExplicitSolver final : public RunView {
 public:
  /// `threads`: the threads asked for; each phase uses them when it has enough work (see
  /// kThreadedLoopsFromParticles), and the results are the same bits for any count. `share`: the
  /// cavities this rank holds of a run over several ranks (solver/rank_link.h); the constructor,
  /// step() and energy() are then collective.
  ExplicitSolver(const Model& model, const TimeStepChoice& step, const ThreadPlan& threads = {}, RankShare share = {});
  ExplicitSolver(const ExplicitSolver&) = delete;  // context_ points into this object
  ExplicitSolver& operator=(const ExplicitSolver&) = delete;

  /// One step of dt. Throws RunError when the run goes wrong (escape, NaN, excessive overlap).
  void step();
  bool finished() const;

  const Model& model() const override { return *model_; }
  double time() const override { return time_; }
  long long steps() const override { return steps_; }
  double dt() const override { return dt_; }
  const ParticleState& particles() const override { return particles_; }
  const Structure& structure() const override { return structure_; }
  const std::vector<Vec3>& cavity_force() const override { return cavity_force_; }
  EnergyLedger energy() const override;
  const PhaseTimer& timer() const override { return timer_; }
  /// The run loop charges the outputs it writes between steps to the step's timer.
  PhaseTimer& timer() { return timer_; }
  long long neighbour_builds() const override { return lists_.builds(); }
  size_t active_contacts() const override { return store_.active(); }
  size_t listed_pairs() const override { return lists_.pairs.size(); }
  size_t listed_walls() const override { return lists_.walls.size(); }
  const std::string& law_description() const { return laws_.description; }
  const ContactLaws& laws() const { return laws_; }
  double skin() const { return skin_; }
  int threads() const { return threads_; }
  /// Every change of the adaptive step so far (empty unless DTADAPT 1).
  const std::vector<StepChange>& step_changes() const { return step_changes_; }
  bool adaptive_step() const { return !ladder_.speeds.empty(); }
  /// Threads the particle loops and, since the last list build, the contact pass run on.
  int loop_threads() const { return loop_threads_; }
  int contact_threads() const { return contact_threads_; }
  /// The complete dynamic state (solver/solver_state.h), and back: a solver built from the same model
  /// and given a saved state continues exactly as the saved one would have. restore_state throws
  /// RunError when the state does not fit this model (sizes, dt, history stride). Over ranks the
  /// state is this rank's own particles only (its ghosts left out), and `placement` says where the
  /// particles of a restored part sit (parallel/state_partition.h; empty: all this rank's own).
  SolverState save_state() const override;
  void restore_state(const SolverState& s, const SlabPlacement& placement = {});
  /// A run over ranks that splits its cavities anew: this rank now holds `share`'s cavities, whose
  /// state is `part` (parallel/state_partition.h). Throws RunError as restore_state does.
  void take_cavities(RankShare share, const SolverState& part, const SlabPlacement& placement = {});
  /// The particles this rank owns (its ghosts aside).
  size_t own_particles() const { return index_of_node_.size(); }
  /// The cavities split over ranks: their ghosts, what this rank sends, the slabs' balance.
  const CavitySlabs& slabs() const { return slabs_; }
  /// The neighbour-list entries (pairs and walls) of each cavity this rank holds; 0 for the others.
  std::vector<long long> entries_per_cavity() const;
  int particle_index(int node_id) const override;
  const Vec3& initial_position(int node_id) const override { return x0_.at(node_id); }

 private:
  /// Half kick and drift of the particles, the structure's first half step; returns the largest
  /// particle move since the lists were built. Throws RunError on a position that is not a number.
  double kick_and_drift(double dt);
  void kick(double half);
  void compute_forces(double dt_for_work);
  void rebuild_lists();
  /// DTADAPT 1: the step of the speeds the particles have now (at a list build).
  void adapt_step();
  /// The laws' coefficients that depend on the step (Lee-Radok's recursion weights) for dt_.
  void set_step(double dt);
  /// The contact pass's threads for the lists just built (or restored), its buffers indexed.
  void choose_contact_threads();
  void update_cavities();
  void check_failures();
  /// Throws RunError with `failure` (null: none), on every rank of a run over several when any has one.
  double max_or_fail(double value, const std::string* failure);
  void check_energy_growth();
  /// Whether particle k is a ghost (another rank's, solver/cavity_slabs.h).
  bool ghost(size_t k) const { return !placement_.ghost.empty() && placement_.ghost[k] != 0; }
  /// After the particles were reordered or restored: the node index and the contact pass's mask.
  void index_particles();
  /// The structural nodes whose forces this rank computes (RankShare::node_owner).
  void share_structure();
  /// Collective when the structure is split: every node's acceleration from the rank computing it.
  void share_node_accelerations();
  bool structure_split() const { return share_.link && !share_.node_owner.empty(); }

  const Model* model_;
  RankShare share_;
  CavitySlabs slabs_;        ///< the cavities split over ranks (inactive without)
  SlabPlacement placement_;  ///< by particle, while slabs_ is active
  std::vector<WallReaction> reaction_log_;
  double dt_;
  double time_ = 0.0;
  long long steps_ = 0;
  double skin_ = 0.0;
  double r_max_ = 0.0;  ///< the model's largest radius (the grid's cells)
  BodyLoads body_;
  ContactLaws laws_;
  MaterialTable materials_;
  ParticleState particles_;
  Structure structure_;
  std::vector<WallPrimitive> walls_;
  std::vector<int> cavity_master_;  ///< structural node index of each cavity's master node
  std::vector<Vec3> cavity_offset_, cavity_velocity_, cavity_force_;
  std::vector<Vec3> reaction_;
  NeighbourLists lists_;
  ContactStore store_;
  ContactWork work_;
  ContactWatch watch_;
  int threads_ = 1, loop_threads_ = 1, contact_threads_ = 1;
  bool thread_every_phase_ = false;
  StepLadder ladder_;
  int rung_ = 0;  ///< the ladder's rung of dt_ (the initial speed's at the start)
  std::vector<StepChange> step_changes_;
  PassBuffers pass_buffers_;
  ContactContext context_;  ///< what the force pass reads besides the particles, set up once
  PhaseTimer timer_;
  std::unordered_map<int, Vec3> x0_;
  std::unordered_map<int, int> index_of_node_;
  double particle_external_ = 0.0;
  std::vector<Vec3> applied_scratch_;
  std::vector<double> run_scratch_;
  bool particle_loads_ = false;
  bool has_facets_ = false;
  double initial_stored_ = 0.0;
  double energy_scale_ = 0.0;  // the ledger's largest term at the energy checks so far
};

}  // namespace pdamp
