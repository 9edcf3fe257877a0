#pragma once
// The structural side of the run: master nodes with lumped masses on springs and dashpots, fixed
// and prescribed degrees of freedom, node loads, body loads and the particles' reactions on the
// cavities they carry. Integrated with the same velocity Verlet step as the particles.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "model/model.h"
#include "solver/body_loads.h"
#include "solver/node_loads.h"

namespace pdamp {

struct StructureState;

enum class DofMode { Free, Fixed, Prescribed };

struct StructuralNode {
  int id = 0;
  Vec3 x0 = Vec3::Zero();  ///< position at the start (before any initial displacement), length
  double mass = 0.0;
  Vec3 u = Vec3::Zero();           ///< displacement from x0, length
  Vec3 v = Vec3::Zero();           ///< velocity at the half step while stepping, at the full step after
  Vec3 v_half = Vec3::Zero();      ///< velocity over the last drift (what the walls move with)
  Vec3 accel = Vec3::Zero();       ///< acceleration at the last full step
  Vec3 force = Vec3::Zero();       ///< total force at the last full step (constraint forces excluded)
  Vec3 reaction = Vec3::Zero();    ///< the particles' force on this node's cavities
  Vec3 constraint = Vec3::Zero();  ///< force the fixed/prescribed DOFs take (a reaction)
  std::array<DofMode, 3> mode{DofMode::Free, DofMode::Free, DofMode::Free};
  std::array<const PrescribedMotion*, 3> motion{nullptr, nullptr, nullptr};
};

/// Energy terms of the structure, accumulated as the run goes.
struct StructureEnergy {
  double dashpot = 0.0;   ///< dissipated by dashpots
  double external = 0.0;  ///< work of node loads and of prescribed motion
};

class Structure {
 public:
  Structure(const Model& model, const BodyLoads& body);

  std::vector<StructuralNode> nodes;
  /// Index of node `id`, or -1.
  int index_of(int id) const;
  const std::vector<int>& ids() const { return ids_; }

  /// First half of the step: half kick and drift, prescribed DOFs placed at time t + dt.
  void begin_step(double t, double dt);
  /// Forces at the new time t (after begin_step), with `reaction[k]` the particles' force on node k;
  /// the work of the loads and dashpots (energy()) is that of the nodes computed here.
  /// `particle_force(node_id, dof, f)` receives node loads that act on particle nodes. `work_dt` is
  /// the step over which the work of this step's forces is charged: dt, or 0 for the forces at t = 0.
  template <typename ParticleForce>
  void compute_forces(double t, double dt, double work_dt, const std::vector<Vec3>& reaction,
                      ParticleForce&& particle_force) {
    load_buffer_.assign(nodes.size(), Vec3::Zero());
    loads_.add(t, load_buffer_, particle_force);
    finish_forces(t, dt, work_dt, reaction);
  }
  /// Second half kick.
  void end_step(double dt);

  /// A run over ranks with the structure split: this rank computes the forces of the nodes marked
  /// 1 only (empty: all), and the others' accelerations come from their ranks (set_accel). Every
  /// rank still drifts and kicks every node, from the same accelerations: the same bits.
  void compute_only(std::vector<std::uint8_t> mask) { computed_ = std::move(mask); }
  bool computes(size_t k) const { return computed_.empty() || computed_[k] != 0; }

  double kinetic_energy() const;
  double spring_energy() const;
  double body_potential() const;  ///< relative to the start
  const StructureEnergy& energy() const { return energy_; }

  /// Restart support (solver/solver_state.h): the dynamic fields of the nodes and the work memory.
  void save_state(StructureState& s) const;
  /// Throws RunError when the node count differs.
  void restore_state(const StructureState& s);

 private:
  void finish_forces(double t, double dt, double work_dt, const std::vector<Vec3>& reaction);
  double prescribed_u(const PrescribedMotion& m, double t, double u_now, double v_half, double dt) const;

  const Model* model_;
  const BodyLoads* body_;
  NodeLoads loads_;
  std::vector<int> ids_;
  std::vector<Vec3> load_buffer_;
  std::vector<Vec3> predicted_, spring_force_, dashpot_force_;  // per-step scratch, kept to avoid allocations
  std::vector<Vec3> last_external_;                             ///< node loads at the last step (trapezoidal work)
  std::vector<Vec3> last_constraint_;
  std::vector<Vec3> last_dashpot_;
  std::vector<double> body_potential0_;
  struct SpringRef {
    const SpringElement* spring;
    int a, b;  // node indices; b = -1 for ground
  };
  std::vector<SpringRef> springs_;
  StructureEnergy energy_;
  std::vector<std::uint8_t> computed_;
};

}  // namespace pdamp
