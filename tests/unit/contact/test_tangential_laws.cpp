// Unit tests of the tangential laws (contact/laws/tangential_laws.h).
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/laws/coulomb.h"
#include "contact/laws/mindlin.h"
#include "contact/laws/viscous_coulomb.h"

using namespace pdamp;

namespace {

ContactInput sliding(const Vec3& slip) {
  ContactInput c;
  c.overlap = 1e-6;
  c.radius = 0.5e-3;
  c.contact_radius = std::sqrt(c.radius * c.overlap);
  c.mass = 2e-5;
  c.slip_inverse_mass = 1e5;  // a slip mass of 1e-5
  c.normal = Vec3::UnitZ();
  c.slip = slip;
  c.dt = 1e-7;
  return c;
}

}  // namespace

TEST_CASE("Coulomb: mu F_n against the slip, never more than stops it in one step", "[laws][tangential]") {
  MaterialPair p;
  p.friction = 0.3;
  double stored = 1;
  const Vec3 f = CoulombTangential::force(sliding(Vec3(0.2, 0.1, 0)), p, 2.0, nullptr, stored);
  CHECK(f.norm() == Approx(0.6));
  CHECK(f.normalized().dot(Vec3(0.2, 0.1, 0).normalized()) == Approx(-1.0));
  CHECK(stored == 0.0);
  // A slip of 1e-3 m/s: stopping it in one step takes m_slip v / dt = 0.1 N < mu F_n = 0.6 N.
  const Vec3 stick = CoulombTangential::force(sliding(Vec3(1e-3, 0, 0)), p, 2.0, nullptr, stored);
  CHECK(stick.x() == Approx(-1e-5 * 1e-3 / 1e-7));
  CHECK(CoulombTangential::force(sliding(Vec3::Zero()), p, 2.0, nullptr, stored) == Vec3::Zero());
}

TEST_CASE("viscous Coulomb: the smaller of mu F_n and GAMT |slip|", "[laws][tangential]") {
  MaterialPair p;
  p.friction = 0.3;
  p.viscous_friction = 10.0;
  double stored = 0;
  CHECK(ViscousCoulombTangential::force(sliding(Vec3(0.01, 0, 0)), p, 2.0, nullptr, stored).x() == Approx(-0.1));
  CHECK(ViscousCoulombTangential::force(sliding(Vec3(1.0, 0, 0)), p, 2.0, nullptr, stored).x() == Approx(-0.6));
}

TEST_CASE("Mindlin: spring k_t = 8 G* a with history, capped by Coulomb, in the tangent plane", "[laws][tangential]") {
  MaterialPair p;
  p.friction = 0.3;
  p.g_star = 3e10;
  double history[3] = {0, 0, 0};
  double stored = 0;
  ContactInput c = sliding(Vec3(0.01, 0, 0));
  const double kt = 8 * 3e10 * c.contact_radius;
  // Step 1: xi = slip dt; F = -k_t xi (no damping without NMODEL 2).
  Vec3 f = MindlinTangential::force(c, p, 100.0, history, stored);
  CHECK(history[0] == Approx(0.01 * 1e-7));
  CHECK(f.x() == Approx(-kt * 1e-9));
  CHECK(stored == Approx(0.5 * kt * 1e-18));
  // Step 2 accumulates.
  f = MindlinTangential::force(c, p, 100.0, history, stored);
  CHECK(history[0] == Approx(2e-9));
  // The contact plane turns: the normal part of xi is projected out.
  history[2] = 5e-9;
  f = MindlinTangential::force(c, p, 100.0, history, stored);
  CHECK(history[2] == 0.0);
  // Past the Coulomb limit the force is mu F_n and the spring holds just that.
  double h2[3] = {1e-3, 0, 0};
  f = MindlinTangential::force(c, p, 1.0, h2, stored);
  CHECK(f.norm() == Approx(0.3));
  CHECK(h2[0] == Approx(0.3 / kt));
}
