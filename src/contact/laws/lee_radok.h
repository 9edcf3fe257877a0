#pragma once
// Modified Lee-Radok (paper eq. 3-5) with a three-parameter Maxwell material, NMODEL 1 when a
// material is viscoelastic:
// F(t) = 4/3 sqrt(R*) int psi*(t - t') d/dt' delta^(3/2) dt', psi* = Einf* + (E0* - Einf*) exp(-t/tau).
// The hereditary integral h = int exp(-(t-t')/tau) d(delta^(3/2)) is updated recursively:
// h_new = exp(-dt/tau) h + ramp * (u_new - u_old), exact for u = delta^(3/2) linear within the step.
// The force is set to zero where it would go negative (the paper's modification of Lee-Radok).
// Stored energy: 2/5 F delta of the clamped force, an estimate while the contact lasts and exact
// once it opens (docs/theory.md).
#include <cmath>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/hertz.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "model/model.h"

namespace pdamp {

struct LeeRadokNormal {
  static constexpr int kModel = 1;
  static constexpr const char* kName = "modified Lee-Radok (three-parameter Maxwell)";
  static constexpr int kHistory = 2;
  static constexpr std::array<const char*, 2> kHistoryNames{"delta^3/2 at the last step", "hereditary integral"};

  static bool applies(const Model& m) { return any_viscoelastic(m); }
  static void validate(const Model&) {}
  /// The recursion's weights for this step: decay exp(-dt/tau), ramp (tau/dt)(1 - exp(-dt/tau)).
  static void resolve(MaterialPair& p, const ContactSettings&, double dt) {
    if (p.tau > 0.0) {
      p.decay = std::exp(-dt / p.tau);
      p.ramp = p.tau / dt * -std::expm1(-dt / p.tau);
    } else {
      p.decay = 0.0;
      p.ramp = 1.0;
    }
  }
  [[gnu::always_inline]] static double force(ContactInput& c, const MaterialPair& p, double* history, double& stored) {
    const double u = c.overlap * std::sqrt(c.overlap);
    const double du = u - history[0];
    history[0] = u;
    history[1] = p.decay * history[1] + p.ramp * du;
    const double scale = 4.0 / 3.0 * c.contact_radius / std::sqrt(c.overlap);  // 4/3 sqrt(R*)
    const double f = scale * (p.einf_star * u + (p.e0_star - p.einf_star) * history[1]);
    const double clamped = f > 0.0 ? f : 0.0;
    stored = 0.4 * clamped * c.overlap;
    return clamped;
  }
  /// The instantaneous modulus governs: the stiffest, shortest contact.
  static double contact_time(double m_eff, double r_eff, const MaterialPair& p, double v) {
    return hertz_contact_time(m_eff, r_eff, p.e_star, v);
  }
  static std::string describe(const ContactSettings&) { return "from the material (Hertz or Lee-Radok)"; }
};

}  // namespace pdamp
