#include "deck/model_builder.h"

#include "core/error.h"
#include "model/model_validation.h"

namespace pdamp {
namespace {

const char* space_name(IdSpace space) {
  switch (space) {
    case IdSpace::Node:
      return "node";
    case IdSpace::MassElement:
      return "mass element";
    case IdSpace::Spring:
      return "spring element";
    case IdSpace::Material:
      return "material";
    case IdSpace::Part:
      return "part";
    case IdSpace::Cavity:
      return "cavity";
    case IdSpace::Shell:
      return "shell element";
    case IdSpace::Curve:
      return "curve";
    case IdSpace::Particle:
      return "particle node";
    case IdSpace::InitialVelocity:
      return "initial velocity for node";
    case IdSpace::InitialDisplacement:
      return "initial displacement for node";
    case IdSpace::HistoryNode:
      return "history node";
  }
  return "id";
}

}  // namespace

ModelBuilder::ModelBuilder(std::string deck_path) { model_.deck_path = std::move(deck_path); }

void ModelBuilder::claim(IdSpace space, int id, const ParsedCard& card, const std::string& field) {
  auto& seen = claimed_[space];
  const auto [it, inserted] = seen.emplace(id, card.where());
  if (!inserted)
    card.fail(field, std::string(space_name(space)) + " " + std::to_string(id) + " is already defined at " +
                         it->second.file + ":" + std::to_string(it->second.line));
}

Model ModelBuilder::finish() {
  model_.build_indices();
  validate_model(model_);
  return std::move(model_);
}

}  // namespace pdamp
