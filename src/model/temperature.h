#pragma once
#include "model/model.h"

namespace pdamp {

/// Elevated temperature: evaluates the curves of *MAT_ADD_TEMPERATURE_CURVES and of *CONTACT_PARTICLE
/// card 2 at the run temperature of *CONTROL_TEMPERATURE and writes their values over the card values
/// (the card values are kept in Material::card and ContactSettings::card_*), so that everything that
/// reads the model afterwards (time step, material table, summary, log) sees the values at T.
/// Checks the curve ids, that each curve belongs to a property the material has, and the values at
/// T (moduli and TAU > 0, EINF <= E0, PR in [0, 0.5), friction >= 0); curves without
/// *CONTROL_TEMPERATURE are an error. A T outside a point curve's abscissas adds a warning (the end
/// value holds). Throws InputError at the curve's field.
void apply_temperature(Model& model);

}  // namespace pdamp
