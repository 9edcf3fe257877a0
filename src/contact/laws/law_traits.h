#pragma once
// What every contact law declares, so that the registry (registered_laws.h, contact_laws.h) can list it in one row.
//
// A normal law is a struct with
//   kModel                     NMODEL of *CONTACT_PARTICLE that selects it
//   kName                      for the log and the summary
//   kHistory, kHistoryNames    the doubles of contact history it keeps (zero on first touch), named
//   applies(model)             for NMODEL 1, which picks Hertz or Lee-Radok from the materials
//   validate(model)            throws InputError naming the deck field that is wrong
//   resolve(pair, settings, dt)  its coefficients in the pair table, once before the loop
//   force(input, pair, history, stored) -> F_n >= 0, with `stored` its elastic energy now
//   contact_time(m*, R*, pair, v)  duration of an impact at speed v, for the time step
//   describe(settings)         one line for the summary
// A tangential law has kModel (TMODEL), kName, kHistory, kHistoryNames, kNeedsSlipMass, validate,
// resolve, force(input, pair, F_n, history, stored) -> force on i, step_limit(model) (the largest
// stable step it allows, infinity when none) and describe.
#include <array>
#include <string>

namespace pdamp {

/// A list of law types: the registry's rows.
template <class... Laws>
struct LawList {};

/// The history names of a law with no history.
using NoHistory = std::array<const char*, 0>;

}  // namespace pdamp
