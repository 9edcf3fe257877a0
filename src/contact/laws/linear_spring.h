#pragma once
// A linear normal spring, NMODEL 3: F = KN delta, no damping. Not a physical law for steel spheres,
// but one with closed forms that do not depend on the impact speed (contact time pi sqrt(m*/KN),
// peak overlap v sqrt(m*/KN)), which makes it a clean check of the kernel. Stored energy 1/2 F delta.
#include <cmath>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "core/error.h"
#include "core/text.h"
#include "model/model.h"

namespace pdamp {

struct LinearSpringNormal {
  static constexpr int kModel = 3;
  static constexpr const char* kName = "linear spring";
  static constexpr int kHistory = 0;
  static constexpr NoHistory kHistoryNames{};

  static bool applies(const Model&) { return true; }
  static void validate(const Model& m) {
    if (!(m.contact.normal_stiffness > 0.0))
      throw InputError(m.contact.where, "CONTACT_PARTICLE", "KN", "NMODEL 3 needs a normal stiffness KN > 0");
  }
  static void resolve(MaterialPair& p, const ContactSettings& s, double /*dt*/) {
    p.normal_stiffness = s.normal_stiffness;
  }
  [[gnu::always_inline]] static double force(ContactInput& c, const MaterialPair& p, double* /*history*/,
                                             double& stored) {
    const double f = p.normal_stiffness * c.overlap;
    stored = 0.5 * f * c.overlap;
    return f;
  }
  static double contact_time(double m_eff, double /*r_eff*/, const MaterialPair& p, double /*v*/) {
    return M_PI * std::sqrt(m_eff / p.normal_stiffness);
  }
  static std::string describe(const ContactSettings& s) {
    return "linear spring, KN = " + format_significant(s.normal_stiffness);
  }
};

}  // namespace pdamp
