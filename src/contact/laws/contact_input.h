#pragma once
// The arguments of a contact law, each explicit (architecture.md, after Chrono's ChSystemSMC).
#include "core/vec3.h"

namespace pdamp {

/// Inputs are set by the force kernel; `normal_damping` is written by the normal law for the
/// tangential law to use.
struct ContactInput {
  double overlap = 0.0;            ///< delta > 0, length (paper eq. 1: (R_i + R_j) - d_ij)
  double overlap_rate = 0.0;       ///< d(delta)/dt, > 0 while approaching, length/time
  Vec3 normal = Vec3::Zero();      ///< unit normal from particle i towards its partner
  Vec3 slip = Vec3::Zero();        ///< tangential velocity of i's contact point relative to the partner's, length/time
  double radius = 0.0;             ///< effective radius R* (curvature included), length
  double mass = 0.0;               ///< effective mass m* = m_i m_j / (m_i + m_j), mass
  double slip_inverse_mass = 0.0;  ///< 1 / the effective mass for tangential slip: sum of 1/m + r^2/I,
                                   ///< 1/mass (set only for laws that declare kNeedsSlipMass; the law
                                   ///< divides only when it needs the mass)
  double dt = 0.0;                 ///< time step, time
  double contact_radius = 0.0;     ///< a = sqrt(R* delta), computed once for both laws, length
  double normal_damping = 0.0;     ///< out of the normal law: its damping coefficient gamma_n, force*time/length
};

}  // namespace pdamp
