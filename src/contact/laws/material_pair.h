#pragma once
// Contact coefficients of one pair of materials, resolved once before the loop
// (architecture.md: "resolve the law for every pair of materials once").

namespace pdamp {

/// Everything a law needs that depends only on the two materials (and the fixed time step). The
/// moduli come from the materials (material_table.cpp); the rest from each law's resolve().
struct MaterialPair {
  double e_star = 0.0;                    ///< effective modulus 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j), force/length^2
  double g_star = 0.0;                    ///< effective shear modulus 1/(2(2-nu_i)(1+nu_i)/E_i + ...), force/length^2
  double friction = 0.0;                  ///< kinetic Coulomb coefficient
  double viscous_friction = 0.0;          ///< GAMT (Haff-Werner), force*time/length
  double damping_beta = 0.0;              ///< damping of the restitution-damped Hertz law (restitution_damping.h)
  double tangential_damping_ratio = 0.0;  ///< gamma_t / gamma_n = sqrt(8 G* / (2 E*)) (both from sqrt(S m*))
  // Three-parameter Maxwell (standard linear solid) relaxation psi(t) = Einf + (E0 - Einf) exp(-t/tau),
  // as effective (reduced, combined) moduli; for two elastic materials E0 = Einf = e_star.
  double e0_star = 0.0;           ///< instantaneous effective modulus
  double einf_star = 0.0;         ///< long-term effective modulus
  double tau = 0.0;               ///< effective relaxation time (0: elastic)
  double decay = 0.0;             ///< exp(-dt/tau)
  double ramp = 0.0;              ///< (tau/dt)(1 - exp(-dt/tau)): weight of this step's increment
  double normal_stiffness = 0.0;  ///< KN of the linear spring law, force/length
};

}  // namespace pdamp
