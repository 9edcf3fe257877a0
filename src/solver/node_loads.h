#pragma once
// Prescribed forces on nodes: harmonic, swept and curve loads (deck.md *LOAD_NODE_*).
#include <cmath>
#include <vector>

#include "core/vec3.h"
#include "model/model.h"

namespace pdamp {

/// The phase (rad) of a sweep at time t, continuous across frequency changes, and its frequency
/// (Hz); `active` is false before the sweep starts or after it ends. A stepped sweep's phase at the
/// start of each dwell comes from `dwell_start` (stepped_dwell_start_phases) when it is given, and is
/// summed over the earlier dwells otherwise: the same sums, in the same order.
double sweep_phase(const SweepLoad& sweep, double t, double& frequency, bool& active,
                   const std::vector<double>* dwell_start = nullptr);

/// A stepped sweep's phase at the start of each of its dwells: the sum of 2 pi f dwell over the
/// earlier ones (one per step, so that a step costs no loop over the dwells).
std::vector<double> stepped_dwell_start_phases(const SweepLoad& sweep);

/// Frequency (Hz) of dwell `step` (0 .. NSTEP-1) of a stepped sweep: NSTEP frequencies from F1 to F2,
/// both included, equally spaced.
inline double stepped_sweep_frequency(const SweepLoad& sweep, int step) {
  const int n = sweep.steps > 1 ? sweep.steps : 1;
  return n == 1 ? sweep.f1 : sweep.f1 + (sweep.f2 - sweep.f1) * step / (n - 1);
}

/// The force of one sine load at time t (0 outside [TSTART, TEND]).
double sine_force(const SineLoad& load, double t);

/// All prescribed node forces. A load lands on a structural node (by its index in
/// `structural_ids`) or, failing that, on a particle node (by node id, looked up at each call
/// since particles are reordered).
class NodeLoads {
 public:
  NodeLoads(const Model& model, const std::vector<int>& structural_ids);
  /// Adds the forces at time t: to `structure[k]`, or to `particles` at particle_index(node id).
  template <typename ParticleForce>
  void add(double t, std::vector<Vec3>& structure, ParticleForce&& particle_force) const {
    for (const auto& a : sines_) apply(a, sine_force(*a.load, t), structure, particle_force);
    for (const auto& a : sweeps_) {
      double frequency = 0.0;
      bool active = false;
      const double phase = sweep_phase(*a.load, t, frequency, active, &a.dwell_start);
      if (active) apply(a, a.load->amplitude * std::sin(phase), structure, particle_force);
    }
    for (const auto& a : curves_)
      apply(a, a.load->scale * model_->curve(a.load->curve)->value(t), structure, particle_force);
  }
  bool empty() const { return sines_.empty() && sweeps_.empty() && curves_.empty(); }

 private:
  template <typename T>
  struct Applied {
    const T* load;
    int index;  // structural node index, or -1: a particle node
  };
  template <typename T, typename ParticleForce>
  static void apply(const Applied<T>& a, double f, std::vector<Vec3>& structure, ParticleForce& particle_force) {
    if (a.index >= 0)
      structure[static_cast<size_t>(a.index)][a.load->dof - 1] += f;
    else
      particle_force(a.load->node, a.load->dof - 1, f);
  }
  std::vector<Applied<SineLoad>> sines_;
  struct AppliedSweep : Applied<SweepLoad> {
    std::vector<double> dwell_start;  // stepped_dwell_start_phases
  };
  std::vector<AppliedSweep> sweeps_;
  std::vector<Applied<CurveLoad>> curves_;
  const Model* model_;
};

}  // namespace pdamp
