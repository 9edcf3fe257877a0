#pragma once
// Hertz with restitution damping (the LIGGGHTS/LAMMPS form), NMODEL 2:
// F = 4/3 E* sqrt(R* d) d + gamma_n d', gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* sqrt(R* d),
// F clamped at zero (no attraction at the end of unloading), with beta calibrated for the clamped
// law so that COR = e holds (restitution_damping.h; LIGGGHTS' -ln e / sqrt(ln^2 e + pi^2) assumes no
// clamp). Stored energy: the elastic part's 2/5 F_elastic delta.
#include <cmath>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/hertz.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "contact/laws/restitution_damping.h"
#include "core/error.h"
#include "core/text.h"
#include "model/model.h"

namespace pdamp {

struct HertzRestitutionNormal {
  static constexpr int kModel = 2;
  static constexpr const char* kName = "Hertz with restitution damping";
  static constexpr int kHistory = 0;
  static constexpr NoHistory kHistoryNames{};

  static bool applies(const Model&) { return true; }
  static void validate(const Model& m) {
    if (!m.contact.restitution_given)
      throw InputError(m.contact.where, "CONTACT_PARTICLE", "COR", "NMODEL 2 needs the coefficient of restitution COR");
  }
  static void resolve(MaterialPair& p, const ContactSettings& s, double /*dt*/) {
    p.damping_beta = clamped_damping_beta(s.restitution);  // calibrated for the clamped law (docs/theory.md)
  }
  [[gnu::always_inline]] static double force(ContactInput& c, const MaterialPair& p, double* /*history*/,
                                             double& stored) {
    const double a = c.contact_radius;
    const double elastic = 4.0 / 3.0 * p.e_star * a * c.overlap;
    const double stiffness = 2.0 * p.e_star * a;
    c.normal_damping = 2.0 * std::sqrt(5.0 / 6.0) * p.damping_beta * std::sqrt(stiffness * c.mass);
    const double f = elastic + c.normal_damping * c.overlap_rate;
    stored = 0.4 * elastic * c.overlap;
    return f > 0.0 ? f : 0.0;
  }
  static double contact_time(double m_eff, double r_eff, const MaterialPair& p, double v) {
    return hertz_contact_time(m_eff, r_eff, p.e_star, v);  // the elastic one: damping lengthens it
  }
  static std::string describe(const ContactSettings& s) {
    return "Hertz with restitution damping, COR = " + format_significant(s.restitution);
  }
};

}  // namespace pdamp
