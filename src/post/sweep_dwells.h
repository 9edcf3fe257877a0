#pragma once
// The dwells of the stepped sine sweeps of a run, read back from OUTDIR/sweep.csv (written by
// `pdamp run` for every *LOAD_NODE_SWEEP with MODE 1), with the phase the force has at the start
// of each dwell.
#include <string>
#include <vector>

namespace pdamp::post {

/// One frequency of a stepped sweep: the force F sin(phase + 2 pi f (t - t_start)) acts on
/// t_start <= t < t_end.
struct Dwell {
  int step = 0;                  ///< 0, 1, ... in the order the sweep plays them
  double frequency = 0.0;        ///< f (Hz)
  double t_start = 0.0;          ///< time units
  double t_end = 0.0;            ///< time units
  double force_amplitude = 0.0;  ///< F (force units)
  /// The force's phase at t_start (rad): the sweep is phase-continuous and starts at phase 0
  /// (deck.md, *LOAD_NODE_SWEEP; solver/node_loads.cpp), so it is the sum of 2 pi f (t_end - t_start)
  /// over the earlier dwells.
  double phase_at_start = 0.0;
};

/// One stepped sweep: its forced node and DOF (1 x, 2 y, 3 z) and its dwells in playing order.
struct StepSweep {
  int node = 0;
  int dof = 0;
  std::vector<Dwell> dwells;
};

/// Reads sweep.csv (header `step,frequency,t_start,t_end,force_amplitude,node,dof`, one row per
/// dwell; a row with step 0 starts the next sweep). Throws InputError naming the file (and the line
/// where it can) when it is missing, lacks a column, or a sweep's steps do not run 0, 1, 2, ... with
/// t_end > t_start and f > 0.
std::vector<StepSweep> read_sweep_dwells(const std::string& path);

}  // namespace pdamp::post
