#pragma once
// sweep.csv: the dwells of each stepped sine sweep, so that `pdamp frf` knows the forcing
// frequency and force at every moment of the run without reading the deck again.
#include <string>

namespace pdamp {

class Model;

/// Writes `path` with the header `step,frequency,t_start,t_end,force_amplitude,node,dof` and one row
/// per dwell of every *LOAD_NODE_SWEEP with MODE 1 (stepped), in deck order; times and
/// frequencies in the deck's units. Temporary name, then rename. Returns false (and writes
/// nothing) when the model has no stepped sweep.
bool write_sweep_table(const Model& model, const std::string& path);

}  // namespace pdamp
