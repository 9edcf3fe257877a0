#pragma once
// Kinetic Coulomb friction (paper eq. 6), TMODEL 1: F = -mu |F_n| slip/|slip|. The slip speed one
// step of the full force would remove is mu |F_n| dt / m_slip; when that exceeds the slip, the force
// stops at what brings the slip to rest (the discrete form of sticking), so a rolling sphere does not
// chatter. Holds no elastic energy.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "model/model.h"

namespace pdamp {

struct CoulombTangential {
  static constexpr int kModel = 1;
  static constexpr const char* kName = "Coulomb friction";
  static constexpr int kHistory = 0;
  static constexpr NoHistory kHistoryNames{};
  static constexpr bool kNeedsSlipMass = true;

  static void validate(const Model&) {}
  static void resolve(MaterialPair&, const ContactSettings&, double /*dt*/) {}
  [[gnu::always_inline]] static Vec3 force(const ContactInput& c, const MaterialPair& p, double normal_force,
                                           double* /*history*/, double& stored) {
    stored = 0.0;
    if (p.friction <= 0.0) return Vec3::Zero();  // before the square root and the division: frictionless decks
    const double speed = c.slip.norm();
    if (speed <= 0.0) return Vec3::Zero();
    const double slip_mass = 1.0 / c.slip_inverse_mass;
    const double magnitude = std::min(p.friction * normal_force, slip_mass * speed / c.dt);
    return c.slip * (-magnitude / speed);
  }
  static double step_limit(const Model&) { return std::numeric_limits<double>::infinity(); }
  static std::string describe(const ContactSettings&) { return "Coulomb (paper eq. 6)"; }
};

}  // namespace pdamp
