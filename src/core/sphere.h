#pragma once
// Volume, mass and moment of inertia of a solid sphere: one definition for the model, the time
// step and the solver, so that they agree to the last bit.
#include <cmath>

namespace pdamp {

/// 4/3 pi r^3, length^3.
inline double sphere_volume(double radius) { return 4.0 / 3.0 * M_PI * std::pow(radius, 3); }

/// density 4/3 pi r^3, mass.
inline double sphere_mass(double density, double radius) { return density * 4.0 / 3.0 * M_PI * std::pow(radius, 3); }

/// 2/5 m r^2 about a diameter, mass*length^2.
inline double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

}  // namespace pdamp
