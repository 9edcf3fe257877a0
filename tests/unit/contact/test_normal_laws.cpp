// Unit tests of the normal laws (contact/laws/hertz.h, hertz_restitution.h, lee_radok.h,
// linear_spring.h) against their formulas, and of the
// Lee-Radok recursion against a directly evaluated hereditary integral (paper eq. 3).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "contact/contact_laws.h"
#include "contact/laws/hertz.h"
#include "contact/laws/hertz_restitution.h"
#include "contact/laws/lee_radok.h"
#include "contact/laws/linear_spring.h"
#include "contact/laws/restitution_damping.h"
#include "contact/material_table.h"
#include "model/material.h"

using namespace pdamp;

namespace {

ContactInput contact(double overlap, double rate = 0.0) {
  ContactInput c;
  c.overlap = overlap;
  c.overlap_rate = rate;
  c.radius = 0.5e-3;
  c.mass = 2.0e-5;
  c.dt = 1e-7;
  c.contact_radius = std::sqrt(c.radius * overlap);
  return c;
}

Material elastic(int id, double e, double nu) {
  Material m;
  m.id = id;
  m.kind = MaterialKind::Elastic;
  m.density = 7860;
  m.youngs_modulus = e;
  m.poisson_ratio = nu;
  return m;
}

Material maxwell(int id, double e0, double einf, double tau, double nu) {
  Material m = elastic(id, e0, nu);
  m.kind = MaterialKind::ViscoelasticMaxwell3;
  m.long_term_modulus = einf;
  m.relaxation_time = tau;
  return m;
}

}  // namespace

TEST_CASE("Hertz: F = 4/3 E* sqrt(R*) d^(3/2), all of it elastic", "[laws][normal]") {
  MaterialPair p;
  p.e_star = 1.0e11;
  ContactInput c = contact(1e-6);
  double stored = 0;
  const double f = HertzNormal::force(c, p, nullptr, stored);
  CHECK(f == Approx(4.0 / 3.0 * 1e11 * std::sqrt(0.5e-3) * std::pow(1e-6, 1.5)).epsilon(1e-14));
  // U = int F d(delta) = 8/15 E* sqrt(R*) delta^(5/2)
  CHECK(stored == Approx(8.0 / 15.0 * 1e11 * std::sqrt(0.5e-3) * std::pow(1e-6, 2.5)).epsilon(1e-14));
}

TEST_CASE("damped Hertz: the LIGGGHTS damping term, clamped at zero", "[laws][normal]") {
  MaterialPair p;
  p.e_star = 1.0e11;
  p.damping_beta = 0.2;
  ContactInput c = contact(1e-6, 0.3);
  double stored = 0;
  const double f = HertzRestitutionNormal::force(c, p, nullptr, stored);
  const double sn = 2.0 * p.e_star * std::sqrt(c.radius * c.overlap);
  const double gamma = 2.0 * std::sqrt(5.0 / 6.0) * 0.2 * std::sqrt(sn * c.mass);
  const double elastic = 4.0 / 3.0 * p.e_star * std::sqrt(c.radius * c.overlap) * c.overlap;
  CHECK(c.normal_damping == Approx(gamma).epsilon(1e-14));
  CHECK(f == Approx(elastic + gamma * 0.3).epsilon(1e-14));
  CHECK(stored == Approx(0.4 * elastic * c.overlap).epsilon(1e-14));  // the spring's energy only
  ContactInput leaving = contact(1e-9, -5.0);                         // fast unloading: the damping would pull
  CHECK(HertzRestitutionNormal::force(leaving, p, nullptr, stored) == 0.0);
}

TEST_CASE("restitution damping: unclamped beta is LIGGGHTS', clamped beta returns the COR", "[laws][normal]") {
  for (double e : {0.3, 0.6, 0.9}) {
    CHECK(damped_hertz_restitution(unclamped_damping_beta(e), false) == Approx(e).epsilon(2e-4));
    CHECK(damped_hertz_restitution(clamped_damping_beta(e), true) == Approx(e).epsilon(2e-4));
    CHECK(clamped_damping_beta(e) > unclamped_damping_beta(e));  // the clamp removes dissipation
  }
  CHECK(clamped_damping_beta(1.0) == 0.0);
}

TEST_CASE("Lee-Radok: the recursion equals the hereditary integral of paper eq. 3", "[laws][normal]") {
  // A loading-unloading history delta(t) = d0 sin(pi t / T); compare with direct quadrature of
  // F(t) = 4/3 sqrt(R) int psi(t - s) du(s), psi = Einf + (E0 - Einf) exp(-t/tau), u = delta^(3/2).
  MaterialPair p;
  p.e0_star = 3e9;
  p.einf_star = 1e9;
  p.tau = 2e-6;
  const double dt = 1e-8, T = 1e-5, d0 = 1e-6, R = 0.5e-3;
  p.decay = std::exp(-dt / p.tau);
  p.ramp = p.tau / dt * -std::expm1(-dt / p.tau);
  double history[2] = {0, 0};
  std::vector<double> u_steps{0.0};
  const int n = static_cast<int>(T / dt);
  double worst = 0, clamped_seen = 0;
  for (int k = 1; k <= n - 1; ++k) {
    const double t = k * dt;
    const double d = d0 * std::sin(M_PI * t / T);
    ContactInput c = contact(d);
    c.radius = R;
    c.contact_radius = std::sqrt(R * d);
    double stored = 0;
    const double f = LeeRadokNormal::force(c, p, history, stored);
    u_steps.push_back(d * std::sqrt(d));
    // Direct quadrature, exact for u linear within each step.
    double integral = 0;
    for (int m = 1; m <= k; ++m) {
      const double du = u_steps[m] - u_steps[m - 1];
      const double a = t - m * dt, b = t - (m - 1) * dt;  // age of the increment's ends
      const double relax = p.tau * (std::exp(-a / p.tau) - std::exp(-b / p.tau)) / dt;
      integral += du * (p.einf_star + (p.e0_star - p.einf_star) * relax);
    }
    const double direct = std::max(0.0, 4.0 / 3.0 * std::sqrt(R) * integral);
    worst = std::max(worst, std::abs(f - direct) / (4.0 / 3.0 * std::sqrt(R) * p.e0_star * std::pow(d0, 1.5)));
    if (direct == 0.0) ++clamped_seen;
    CHECK(f >= 0.0);
  }
  CHECK(worst < 1e-12);
  CHECK(clamped_seen > 0);  // the unloading reaches the clamp, so that branch is covered too
}

TEST_CASE("linear spring: F = KN delta, U = KN delta^2 / 2, contact time pi sqrt(m*/KN)", "[laws][normal]") {
  MaterialPair p;
  p.normal_stiffness = 2.5e6;
  ContactInput c = contact(3e-6, 0.1);
  double stored = 0;
  CHECK(LinearSpringNormal::force(c, p, nullptr, stored) == Approx(7.5).epsilon(1e-14));
  CHECK(stored == Approx(0.5 * 2.5e6 * 9e-12).epsilon(1e-14));
  CHECK(LinearSpringNormal::contact_time(1e-3, 1.0, p, 5.0) == Approx(M_PI * std::sqrt(1e-3 / 2.5e6)).epsilon(1e-14));
  CHECK(LinearSpringNormal::contact_time(1e-3, 1.0, p, 0.1) == LinearSpringNormal::contact_time(1e-3, 1.0, p, 9.0));
}

TEST_CASE("material pairs: effective moduli and the relaxation time against a partner", "[laws][materials]") {
  ContactSettings contact;
  Model model;  // NMODEL 1 with a viscoelastic material: Lee-Radok, whose resolve() sets decay and ramp
  model.materials = {maxwell(3, 3e9, 1e9, 1e-5, 0.35)};
  const ContactLaws laws = select_contact_laws(model);
  REQUIRE(laws.normal.name == LeeRadokNormal::kName);
  const Material steel = elastic(1, 2e11, 0.3), glass = elastic(2, 7e10, 0.22);
  const MaterialPair sg = combine_materials(steel, glass, 0.3, contact, laws, 1e-7);
  CHECK(sg.e_star == Approx(1.0 / ((1 - 0.09) / 2e11 + (1 - 0.0484) / 7e10)));
  CHECK(sg.g_star == Approx(1.0 / (2 * (2 - 0.3) * 1.3 / 2e11 + 2 * (2 - 0.22) * 1.22 / 7e10)));
  CHECK(sg.tau == 0.0);
  Material rigid;
  rigid.kind = MaterialKind::Rigid;
  rigid.youngs_modulus = 0.0;
  const MaterialPair sr = combine_materials(steel, rigid, 0.2, contact, laws, 1e-7);
  CHECK(sr.e_star == Approx(2e11 / (1 - 0.09)));  // the rigid wall adds no compliance
  CHECK(sr.friction == 0.2);

  const Material poly = maxwell(3, 3e9, 1e9, 1e-5, 0.35);
  const double r0 = 3e9 / (1 - 0.35 * 0.35), rinf = 1e9 / (1 - 0.35 * 0.35);
  const MaterialPair pp = combine_materials(poly, poly, 0.3, contact, laws, 1e-7);
  CHECK(pp.e0_star == Approx(r0 / 2));
  CHECK(pp.einf_star == Approx(rinf / 2));
  CHECK(pp.tau == 1e-5);  // the same material on both sides relaxes with its own tau
  const MaterialPair pr = combine_materials(poly, rigid, 0.3, contact, laws, 1e-7);
  CHECK(pr.tau == 1e-5);
  CHECK(pr.e0_star == Approx(r0));
  // Against an elastic spring k: tau' = tau (k + E0) / (k + Einf).
  const double k = 2e11 / (1 - 0.09);
  const MaterialPair ps = combine_materials(poly, steel, 0.3, contact, laws, 1e-7);
  CHECK(ps.tau == Approx(1e-5 * (k + r0) / (k + rinf)));
  CHECK(ps.einf_star == Approx(rinf * k / (rinf + k)));
  CHECK(ps.decay == Approx(std::exp(-1e-7 / ps.tau)));
}
