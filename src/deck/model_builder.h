#pragma once
// Collects entities from the keyword handlers, refusing duplicate ids as they arrive, and
// validates the whole model once every keyword is read (references, physics, geometry).
#include <map>
#include <string>
#include <unordered_map>

#include "deck/card_parser.h"
#include "model/model.h"

namespace pdamp {

enum class IdSpace {
  Node,
  MassElement,
  Spring,
  Material,
  Part,
  Cavity,
  Shell,
  Curve,
  Particle,
  InitialVelocity,
  InitialDisplacement,
  HistoryNode
};

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string deck_path);

  /// The model under construction; handlers append to it.
  Model& model() { return model_; }

  /// Records `id` in its id space; throws InputError at `card`/`field` when it is already taken.
  void claim(IdSpace space, int id, const ParsedCard& card, const std::string& field);

  /// Runs every cross-keyword check and returns the finished model.
  Model finish();

 private:
  Model model_;
  std::map<IdSpace, std::unordered_map<int, SourceLocation>> claimed_;
};

}  // namespace pdamp
