#pragma once
// Coulomb friction regularised with viscous friction (Haff and Werner), TMODEL 2:
// F = -min(mu |F_n|, GAMT |slip|) slip/|slip|. Holds no elastic energy.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "core/error.h"
#include "core/sphere.h"
#include "core/text.h"
#include "model/model.h"

namespace pdamp {

struct ViscousCoulombTangential {
  static constexpr int kModel = 2;
  static constexpr const char* kName = "Coulomb friction with viscous regularisation";
  static constexpr int kHistory = 0;
  static constexpr NoHistory kHistoryNames{};
  static constexpr bool kNeedsSlipMass = false;

  static void validate(const Model& m) {
    if (m.contact.viscous_friction <= 0)
      throw InputError(m.contact.where, "CONTACT_PARTICLE", "GAMT",
                       "TMODEL 2 needs a viscous friction coefficient GAMT > 0");
  }
  static void resolve(MaterialPair& p, const ContactSettings& s, double /*dt*/) {
    p.viscous_friction = s.viscous_friction;
  }
  [[gnu::always_inline]] static Vec3 force(const ContactInput& c, const MaterialPair& p, double normal_force,
                                           double* /*history*/, double& stored) {
    stored = 0.0;
    const double speed = c.slip.norm();
    if (speed <= 0.0) return Vec3::Zero();
    const double magnitude = std::min(p.friction * normal_force, p.viscous_friction * speed);
    return c.slip * (-magnitude / speed);
  }
  /// The force is explicit: GAMT dt must stay below the slip mass (2/7 m for a sphere on a wall), or
  /// it overshoots and chatters; half of that.
  static double step_limit(const Model& m) {
    double limit = std::numeric_limits<double>::infinity();
    for (const ParticleSphere& p : m.particles)
      limit = std::min(limit, 0.5 * (2.0 / 7.0) * sphere_mass(m.part_material(p.part).density, p.radius) /
                                  m.contact.viscous_friction);
    return limit;
  }
  static std::string describe(const ContactSettings& s) {
    return "Coulomb with viscous friction GAMT = " + format_significant(s.viscous_friction);
  }
};

}  // namespace pdamp
