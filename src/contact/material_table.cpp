#include "contact/material_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdamp {
namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// Reduced moduli E/(1 - nu^2) of one side; a rigid wall with E = 0 does not deform (infinite).
struct Side {
  double instantaneous = kInfinite;  // E0 / (1 - nu^2)
  double long_term = kInfinite;      // Einf / (1 - nu^2)
  double tau = 0.0;
  double shear_compliance = 0.0;  // 2 (2 - nu)(1 + nu) / E
};

Side side_of(const Material& m) {
  Side s;
  if (m.kind == MaterialKind::Rigid && m.youngs_modulus == 0.0) return s;
  const double reduce = 1.0 - m.poisson_ratio * m.poisson_ratio;
  s.instantaneous = m.youngs_modulus / reduce;
  s.long_term = m.kind == MaterialKind::ViscoelasticMaxwell3 ? m.long_term_modulus / reduce : s.instantaneous;
  s.tau = m.kind == MaterialKind::ViscoelasticMaxwell3 ? m.relaxation_time : 0.0;
  s.shear_compliance = 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
  return s;
}

double series(double a, double b) {
  if (std::isinf(a)) return b;
  if (std::isinf(b)) return a;
  return a * b / (a + b);
}

// A standard linear solid in series with a spring k relaxes as a standard linear solid with
// tau' = tau (k + E0) / (k + Einf) (docs/theory.md); for k -> infinity, tau' = tau.
double relaxation_against(const Side& viscous, double k) {
  if (std::isinf(k)) return viscous.tau;
  return viscous.tau * (k + viscous.instantaneous) / (k + viscous.long_term);
}

}  // namespace

int MaterialTable::index_of(int material_id) const {
  return static_cast<int>(std::find(ids.begin(), ids.end(), material_id) - ids.begin());
}

MaterialPair combine_materials(const Material& a, const Material& b, double friction, const ContactSettings& contact,
                               const ContactLaws& laws, double dt) {
  const Side sa = side_of(a), sb = side_of(b);
  MaterialPair p;
  p.e0_star = series(sa.instantaneous, sb.instantaneous);
  p.einf_star = series(sa.long_term, sb.long_term);
  const double shear = sa.shear_compliance + sb.shear_compliance;
  p.g_star = shear > 0.0 ? 1.0 / shear : kInfinite;
  // Stiffness scaling (SFS): every modulus by one factor, so their ratios, the relaxation time and
  // the restitution stay; the contacts get softer and last longer.
  const double scale = contact.stiffness_scale;
  p.e0_star *= scale;
  p.einf_star *= scale;
  p.e_star = p.e0_star;
  p.g_star *= scale;
  p.friction = friction;
  // Effective relaxation time: exact when one side is elastic (or rigid) or both sides are the same
  // material; for two different viscoelastic materials a weighted mean (docs/theory.md).
  if (sa.tau > 0.0 && sb.tau > 0.0) {
    const double wa = 1.0 / sa.long_term - 1.0 / sa.instantaneous;
    const double wb = 1.0 / sb.long_term - 1.0 / sb.instantaneous;
    const double ta = relaxation_against(sa, sb.instantaneous), tb = relaxation_against(sb, sa.instantaneous);
    const bool same = sa.instantaneous == sb.instantaneous && sa.long_term == sb.long_term && sa.tau == sb.tau;
    p.tau = same ? sa.tau : (wa * ta + wb * tb) / (wa + wb);
  } else if (sa.tau > 0.0) {
    p.tau = relaxation_against(sa, sb.instantaneous);
  } else if (sb.tau > 0.0) {
    p.tau = relaxation_against(sb, sa.instantaneous);
  }
  laws.resolve_normal(p, contact, dt);
  laws.resolve_tangential(p, contact, dt);
  return p;
}

MaterialTable build_material_table(const Model& model, const ContactLaws& laws, double dt) {
  MaterialTable t;
  for (const Material& m : model.materials) t.ids.push_back(m.id);
  const size_t n = t.ids.size();
  t.particle_particle.resize(n * n);
  t.particle_wall.resize(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const Material& a = model.materials[i];
      const Material& b = model.materials[j];
      // Rigid-rigid pairs never touch; skip them rather than divide by nothing.
      if (a.kind == MaterialKind::Rigid && b.kind == MaterialKind::Rigid) continue;
      t.particle_particle[i * n + j] = combine_materials(a, b, model.contact.friction, model.contact, laws, dt);
      t.particle_wall[i * n + j] = combine_materials(a, b, model.contact.wall_friction, model.contact, laws, dt);
    }
  return t;
}

}  // namespace pdamp
