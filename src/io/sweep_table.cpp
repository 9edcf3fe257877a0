#include "io/sweep_table.h"

#include <sstream>

#include "io/csv_writers.h"
#include "io/whole_file.h"
#include "model/model.h"
#include "solver/node_loads.h"

namespace pdamp {

bool write_sweep_table(const Model& model, const std::string& path) {
  bool any = false;
  for (const SweepLoad& s : model.sweep_loads) any = any || s.mode == SweepMode::Stepped;
  if (!any) return false;
  std::ostringstream out;
  out << "step,frequency,t_start,t_end,force_amplitude,node,dof\n";
  for (const SweepLoad& s : model.sweep_loads) {
    if (s.mode != SweepMode::Stepped) continue;
    for (int k = 0; k < s.steps; ++k)
      out << k << "," << csv_number(stepped_sweep_frequency(s, k)) << "," << csv_number(k * s.dwell) << ","
          << csv_number((k + 1) * s.dwell) << "," << csv_number(s.amplitude) << "," << s.node << "," << s.dof << "\n";
  }
  write_whole_file(path, out.str());
  return true;
}

}  // namespace pdamp
