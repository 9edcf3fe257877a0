#pragma once
// The time step: DTINIT when given, else TSSFAC times the smaller of a fraction of the Rayleigh
// time and a fraction of the normal law's contact time at the impact speed VMAX (or an estimate of
// it), and below any limit the tangential law sets.
#include <string>

#include "model/model.h"

namespace pdamp {

struct TimeStepChoice {
  double dt = 0.0;
  double rayleigh_time = 0.0;  ///< smallest over the particles (0: no particles)
  double contact_time = 0.0;   ///< the normal law's contact time at `impact_speed` (0: no particles)
  double impact_speed = 0.0;
  bool speed_estimated = false;  ///< VMAX was 0 and the speed was estimated
  std::string governs;  ///< "DTINIT", "Rayleigh time", "contact time", "structure", "viscous friction" or "end time"
  std::string explanation;  ///< one line for the log
};

/// Fractions of the characteristic times a step may take (docs/theory.md).
constexpr double kRayleighFraction = 0.2;
constexpr double kStepsPerContact = 50.0;

TimeStepChoice choose_time_step(const Model& model);

/// Rayleigh wave time across a sphere: pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(double radius, double density, double youngs, double poisson);

}  // namespace pdamp
