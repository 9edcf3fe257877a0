#include "solver/run_failures.h"

#include <cmath>

#include "core/text.h"

namespace pdamp {

std::string at_step(double time, long long steps, const std::string& message) {
  return "t = " + format_real(time) + " (step " + std::to_string(steps) + "): " + message;
}

std::string not_finite_message(int node_id) {
  return "particle " + std::to_string(node_id) +
         " has a position that is not a number; likely cause: an unstable time step or a bad load";
}

std::string escape_message(int node_id, int cavity_id) {
  return "particle " + std::to_string(node_id) + " left cavity " + std::to_string(cavity_id) +
         "; likely cause: the time step is too large for its speed, or the wall is too soft (wall E)";
}

std::string overlap_message(int node_id, int partner_node, int cavity_id, double fraction, double limit) {
  std::string who = "particle " + std::to_string(node_id);
  who += partner_node >= 0 ? " and particle " + std::to_string(partner_node)
                           : " and the wall of cavity " + std::to_string(cavity_id);
  return who + " overlap by " + format_real(std::round(fraction * 1000) / 10) + " % of a radius (limit " +
         format_real(limit * 100) +
         " %); likely cause: the time step is too large for the impact speed (set VMAX or DTINIT)";
}

std::string energy_growth_message(double created, double scale, double limit) {
  const std::string cause =
      "; likely cause: the time step is too large for the stiffest contact or spring (lower DTINIT or TSSFAC, or "
      "raise VMAX on *CONTROL_PARTICLE)";
  if (!std::isfinite(created)) return "the energy ledger is no longer a finite number" + cause;
  return "the energy ledger grew by " + format_significant(created) + " from nothing (" +
         format_significant(scale > 0 ? created / scale : created) + " of its largest term " +
         format_significant(scale) + ", the limit " + format_significant(limit) + ")" + cause;
}

}  // namespace pdamp
