#pragma once
// The run's materials and the contact coefficients of every pair of them, resolved once: the
// materials' effective moduli here, what each law adds by its own resolve() (contact_laws.h).
#include <vector>

#include "contact/contact_laws.h"
#include "contact/laws/material_pair.h"
#include "model/model.h"

namespace pdamp {

struct MaterialTable {
  std::vector<int> ids;                         ///< material id of each index
  std::vector<MaterialPair> particle_particle;  ///< [a * n + b]
  std::vector<MaterialPair> particle_wall;      ///< [particle material * n + wall material]

  int count() const { return static_cast<int>(ids.size()); }
  int index_of(int material_id) const;
};

/// Builds the table for the model's materials and the run's laws at time step `dt` (the Maxwell
/// recursion's weights depend on it).
MaterialTable build_material_table(const Model& model, const ContactLaws& laws, double dt);

/// The pair coefficients of materials a and b (b may be a rigid wall with E = 0: no compliance),
/// completed by both laws.
MaterialPair combine_materials(const Material& a, const Material& b, double friction, const ContactSettings& contact,
                               const ContactLaws& laws, double dt);

}  // namespace pdamp
