#pragma once
// What must match between the run that wrote a restart file and the run that reads it: the
// particles (node, part, radius, initial position), the nodes, the time step and the output
// requests. Not the end time or end cycle: a restart may run further.
#include <string>

namespace pdamp {

class Model;

struct ModelFingerprint {
  std::string hash;   ///< hex, of all of it (what restart files have always held)
  std::string facts;  ///< one "name: value" line per thing, to say which differs and how
};

ModelFingerprint model_fingerprint(const Model& model, double dt);

/// The facts that differ, "particles: 64 in the restart file, 80 in the deck; time step: ...";
/// empty when none does.
std::string fingerprint_differences(const std::string& file_facts, const std::string& deck_facts);

}  // namespace pdamp
