#pragma once
// The energy ledger of deck.md section 4, by mechanism.

namespace pdamp {

struct EnergyLedger {
  double ke_particles = 0.0;  ///< translational + rotational
  double ke_structure = 0.0;
  double pe_springs = 0.0;
  double pe_contact = 0.0;  ///< elastic energy held in the contacts now
  double pe_body = 0.0;     ///< gravity and centrifugal potential, relative to the start
  double w_external = 0.0;  ///< work of node loads, prescribed motion and Coriolis
  double e_dashpot = 0.0;   ///< dissipated so far, by mechanism
  double e_pp_normal = 0.0, e_pp_friction = 0.0, e_pw_normal = 0.0, e_pw_friction = 0.0;
  double initial_stored = 0.0;

  double stored() const { return ke_particles + ke_structure + pe_springs + pe_contact + pe_body; }
  double dissipated() const { return e_dashpot + e_pp_normal + e_pp_friction + e_pw_normal + e_pw_friction; }
  /// w_external - (stored + dissipated - initial stored): ~0 in a sound run.
  double balance() const { return w_external - (stored() + dissipated() - initial_stored); }
};

}  // namespace pdamp
