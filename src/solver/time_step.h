#pragma once
// The time step: DTINIT when given, else TSSFAC times the smaller of a fraction of the Rayleigh
// time and a fraction of the normal law's contact time at the impact speed VMAX (or an estimate of
// it), and below any limit the tangential law sets.
#include <string>
#include <vector>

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
  /// Steps that resolve the shortest contact too coarsely (DTINIT, or TSSFAC above 2.5): one
  /// sentence each, naming the contact and the step that would do; `check` and `run` print them.
  std::vector<std::string> warnings;
  double steps = 0.0;  ///< to the end time at this step, or ENDCYC when it comes first
};

/// Fractions of the characteristic times a step may take (docs/theory.md).
constexpr double kRayleighFraction = 0.2;
constexpr double kStepsPerContact = 50.0;
/// Fewer steps than this across the shortest contact draw a warning (a Hertz impact overshoots).
constexpr double kFewestStepsPerContact = 20.0;
/// A run of more steps than this draws a warning (days of computing); of more than the limit, it is
/// refused: the time t + dt keeps less than 1e-4 of dt in a double, and the run would take years.
constexpr double kManySteps = 1e9;
constexpr double kManyParticleSteps = 1e12;  ///< a day on one core at 1e7 a second
constexpr double kMostSteps = 1e12;

/// Throws InputError when DTADAPT 1 comes with a fixed DTINIT, or when the run would need more
/// than kMostSteps steps.
TimeStepChoice choose_time_step(const Model& model);

/// DTADAPT 1: the automatic step at a ladder of impact speeds around the initial one (VMAX or its
/// estimate), from kLadderBottom times it up in steps of sqrt 2, so that the run can take the
/// step of the speed it measures at each list build (the step of the first rung at or above it)
/// without deriving the time scales again. The bottom rung is the slowest speed a step is ever
/// chosen for: at rest the contact time would be unbounded.
struct StepLadder {
  std::vector<double> speeds;  ///< ascending
  std::vector<double> steps;   ///< the automatic step at each speed
  /// The first rung at or above speed v (the top one beyond it).
  int rung_for(double v) const;
  /// The rung whose step is closest to dt (a restored step).
  int rung_of_step(double dt) const;
};
constexpr double kLadderBottom = 0.125;
constexpr int kLadderRungs = 21;  ///< 1/8 to 128 times the initial speed
constexpr int kLadderStart = 6;   ///< the rung of the initial speed itself
StepLadder step_ladder(const Model& model, const TimeStepChoice& initial);

/// Rayleigh wave time across a sphere: pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(double radius, double density, double youngs, double poisson);

}  // namespace pdamp
