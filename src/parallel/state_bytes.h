#pragma once
// A run's state as bytes, for the messages between ranks: every field of every part, through the
// field lists (core/field_list.h), each vector as its length and its raw entries.
#include <vector>

#include "solver/solver_state.h"

namespace pdamp {

std::vector<unsigned char> state_bytes(const SolverState& s);
/// Throws RunError when the bytes end early or run over (a message that is not a state).
SolverState state_from_bytes(const std::vector<unsigned char>& bytes);

}  // namespace pdamp
