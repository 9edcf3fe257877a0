#pragma once
// Hertz (elastic) normal contact, the paper's incremental form: F = 4/3 E* sqrt(R*) delta^(3/2).
// Its exact increments dF = F(delta_new) - F(delta_old) telescope to this closed form, so no history
// is kept. Stored energy U = 8/15 E* sqrt(R*) delta^(5/2) = 2/5 F delta.
#include <cmath>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "model/model.h"

namespace pdamp {

/// Hertz contact time of an impact at speed v: 2.868 (m*^2 / (R* E*^2 v))^(1/5).
inline double hertz_contact_time(double m_eff, double r_eff, double e_eff, double v) {
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}

/// Whether some material of the model is viscoelastic (NMODEL 1 then means Lee-Radok).
inline bool any_viscoelastic(const Model& m) {
  for (const Material& mat : m.materials)
    if (mat.kind == MaterialKind::ViscoelasticMaxwell3) return true;
  return false;
}

struct HertzNormal {
  static constexpr int kModel = 1;
  static constexpr const char* kName = "Hertz";
  static constexpr int kHistory = 0;
  static constexpr NoHistory kHistoryNames{};

  static bool applies(const Model& m) { return !any_viscoelastic(m); }
  static void validate(const Model&) {}
  static void resolve(MaterialPair&, const ContactSettings&, double /*dt*/) {}
  [[gnu::always_inline]] static double force(ContactInput& c, const MaterialPair& p, double* /*history*/,
                                             double& stored) {
    const double f = 4.0 / 3.0 * p.e_star * c.contact_radius * c.overlap;  // a delta = sqrt(R) delta^(3/2)
    stored = 0.4 * f * c.overlap;
    return f;
  }
  static double contact_time(double m_eff, double r_eff, const MaterialPair& p, double v) {
    return hertz_contact_time(m_eff, r_eff, p.e_star, v);
  }
  static std::string describe(const ContactSettings&) { return "from the material (Hertz or Lee-Radok)"; }
};

}  // namespace pdamp
