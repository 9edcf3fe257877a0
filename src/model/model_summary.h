#pragma once
#include <ostream>
#include <string>

#include "model/model.h"

namespace pdamp {

/// The human-readable model summary of `pdamp check` and the run log: structural nodes with masses
/// and springs, cavities, materials, particles per part with count, radii and mass, loads, outputs,
/// the LS-DYNA fields read but ignored, and warnings. Values are in the deck's units.
/// `contact_laws` is the contact-law registry's account of the chosen laws (ContactLaws::summary):
/// the model knows the laws only by number.
void write_model_summary(const Model& model, const std::string& contact_laws, std::ostream& out);

}  // namespace pdamp
