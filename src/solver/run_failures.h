#pragma once
// The messages of a run that goes wrong: what happened, to which particle, and the likely cause.
// Each names the time and step; the solver throws them as RunError.
#include <string>

namespace pdamp {

/// "t = T (step N): MESSAGE".
std::string at_step(double time, long long steps, const std::string& message);

/// A particle whose position is not a number.
std::string not_finite_message(int node_id);

/// A particle whose centre crossed its cavity's wall.
std::string escape_message(int node_id, int cavity_id);

/// Two particles (partner_node >= 0) or a particle and a cavity wall overlapping by `fraction`
/// of the smaller radius, past `limit`.
std::string overlap_message(int node_id, int partner_node, int cavity_id, double fraction, double limit);

/// The energy ledger shows `created` energy from nothing, past `limit` x `scale` (its largest term).
std::string energy_growth_message(double created, double scale, double limit);

}  // namespace pdamp
