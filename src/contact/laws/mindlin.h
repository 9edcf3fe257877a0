#pragma once
// Mindlin-type tangential spring with history and a Coulomb limit (LIGGGHTS' `tangential history`),
// TMODEL 3: the shear displacement xi accumulates slip * dt in the contact plane (its normal part is
// projected out each step as the plane turns, as LAMMPS' granular pair styles do),
// F = -k_t xi - gamma_t slip with k_t = 8 G* sqrt(R* delta); when |F| > mu F_n the force is scaled to
// the limit and xi shortened to match. gamma_t follows the restitution damping of the normal law.
// Stored energy 1/2 k_t |xi|^2.
#include <cmath>
#include <limits>
#include <string>

#include "contact/laws/contact_input.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/material_pair.h"
#include "model/model.h"

namespace pdamp {

struct MindlinTangential {
  static constexpr int kModel = 3;
  static constexpr const char* kName = "Mindlin spring with Coulomb limit";
  static constexpr int kHistory = 3;
  static constexpr std::array<const char*, 3> kHistoryNames{"shear displacement x", "shear displacement y",
                                                            "shear displacement z"};
  static constexpr bool kNeedsSlipMass = false;

  static void validate(const Model&) {}
  /// gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(8 G* / (2 E*)) (both from sqrt(S m*)).
  static void resolve(MaterialPair& p, const ContactSettings&, double /*dt*/) {
    p.tangential_damping_ratio = std::isfinite(p.g_star) && p.e_star > 0 ? std::sqrt(4.0 * p.g_star / p.e_star) : 0.0;
  }
  [[gnu::always_inline]] static Vec3 force(const ContactInput& c, const MaterialPair& p, double normal_force,
                                           double* history, double& stored) {
    Vec3 xi(history[0], history[1], history[2]);
    xi -= xi.dot(c.normal) * c.normal;  // keep xi in the current tangent plane (the contact has turned)
    xi += c.slip * c.dt;

    const double stiffness = 8.0 * p.g_star * c.contact_radius;
    const double gamma = c.normal_damping * p.tangential_damping_ratio;
    Vec3 f = -stiffness * xi - gamma * c.slip;
    const double limit = p.friction * normal_force;
    const double magnitude2 = f.squaredNorm();
    if (magnitude2 > limit * limit) {
      f *= limit / std::sqrt(magnitude2);
      xi = stiffness > 0.0 ? Vec3(-f / stiffness) : Vec3(Vec3::Zero());  // sliding: the spring holds the limit force
    }
    history[0] = xi.x();
    history[1] = xi.y();
    history[2] = xi.z();
    stored = 0.5 * stiffness * xi.squaredNorm();
    return f;
  }
  static double step_limit(const Model&) { return std::numeric_limits<double>::infinity(); }
  static std::string describe(const ContactSettings&) { return "Mindlin spring with a Coulomb limit"; }
};

}  // namespace pdamp
