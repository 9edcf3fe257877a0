// verification.md item 3: modified Lee-Radok contact (paper eq. 3-5) with a three-parameter Maxwell
// material (*MAT_VISCOELASTIC_MAXWELL3), sphere on a rigid flat wall:
// - TAU far below the contact time: the material has relaxed, the impact is elastic (COR -> 1) with
//   the long-term modulus, and lasts the Hertz contact time with EINF;
// - TAU far above: the impact is elastic with the instantaneous modulus E0 (Hertz time with E0);
// - in between the COR has a minimum; the normal force is never negative; the kinetic energy lost
//   equals the ledger's e_pw_normal.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/sphere.h"
#include "support/run_deck.h"

using pdamp::test::box_deck;
using pdamp::test::DeckRun;

namespace {

constexpr double kRho = 1200.0, kE0 = 3.0e9, kEinf = 1.0e9, kNu = 0.35, kR = 0.001, kV = 0.5;
const double kMass = pdamp::sphere_mass(kRho, kR);

double hertz_time(double e) {
  const double e_star = e / (1 - kNu * kNu);  // against a rigid wall
  return 2.868 * std::pow(kMass * kMass / (kR * e_star * e_star * kV), 0.2);
}

struct Impact {
  double restitution = 0, contact_time = 0, min_normal_force = 0, ke_lost = 0, ledger_normal = 0, balance = 0;
};

Impact impact(double tau) {
  char material[160];
  std::snprintf(material, sizeof material, "*MAT_VISCOELASTIC_MAXWELL3\n1, %.17g, %.17g, %.17g, %.17g, %.17g\n", kRho,
                kE0, kEinf, tau, kNu);
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.0989\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n*CONTROL_PARTICLE\n0.5\n"
      "*CONTROL_TERMINATION\n1.0\n",
      "-0.1, -0.1, -0.1, 0.1, 0.1, 0.1", material);
  DeckRun run(deck);
  Impact r;
  const double ke0 = run->energy().ke_particles;
  double prev = -1, t_prev = 0, t_start = 0;
  bool touched = false;
  for (int k = 0; k < 20000000; ++k) {
    run->step();
    const double d = kR - (run.x(2).z() + 0.1);
    if (d > 0 && prev <= 0) t_start = t_prev + (run->time() - t_prev) * (-prev) / (d - prev);
    if (d > 0) {
      touched = true;
      r.min_normal_force = std::min(r.min_normal_force, run.force(2).z());  // the wall pushes up (+z)
    }
    if (touched && d <= 0) {
      r.contact_time = t_prev + (run->time() - t_prev) * prev / (prev - d) - t_start;
      break;
    }
    prev = d;
    t_prev = run->time();
  }
  const pdamp::EnergyLedger e = run->energy();
  r.restitution = run.v(2).z() / kV;
  r.ke_lost = ke0 - e.ke_particles;
  r.ledger_normal = e.e_pw_normal;
  r.balance = e.balance();
  return r;
}

}  // namespace

TEST_CASE("Lee-Radok: elastic limits with the long-term and instantaneous moduli", "[verification][lee-radok]") {
  const Impact relaxed = impact(hertz_time(kEinf) * 1e-5);
  std::printf("Lee-Radok TAU << T: COR %.6f, contact time %.5g (Hertz with EINF %.5g)\n", relaxed.restitution,
              relaxed.contact_time, hertz_time(kEinf));
  CHECK(relaxed.restitution > 0.9995);
  CHECK(relaxed.contact_time == Approx(hertz_time(kEinf)).epsilon(0.005));

  const Impact glassy = impact(hertz_time(kE0) * 1e5);
  std::printf("Lee-Radok TAU >> T: COR %.6f, contact time %.5g (Hertz with E0 %.5g)\n", glassy.restitution,
              glassy.contact_time, hertz_time(kE0));
  CHECK(glassy.restitution > 0.9995);
  CHECK(glassy.contact_time == Approx(hertz_time(kE0)).epsilon(0.005));
}

TEST_CASE("Lee-Radok: the COR has a minimum in between; force never negative; ledger exact",
          "[verification][lee-radok]") {
  const double t_mid = std::sqrt(hertz_time(kE0) * hertz_time(kEinf));
  double lowest = 1.0, lowest_ratio = 0.0, first = 0.0, last = 0.0;
  for (double ratio : {1e-3, 1e-2, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3}) {
    const Impact r = impact(ratio * t_mid);
    std::printf("Lee-Radok TAU/T = %-6g COR %.5f  contact time %.4g  min force %.3g  KE lost %.6g  ledger %.6g\n",
                ratio, r.restitution, r.contact_time, r.min_normal_force, r.ke_lost, r.ledger_normal);
    INFO("TAU / T = " << ratio);
    CHECK(r.min_normal_force >= 0.0);
    CHECK(std::abs(r.ke_lost - r.ledger_normal) < 1e-3 * 0.5 * kMass * kV * kV);
    CHECK(std::abs(r.balance) < 1e-3 * 0.5 * kMass * kV * kV);
    if (r.restitution < lowest) {
      lowest = r.restitution;
      lowest_ratio = ratio;
    }
    if (ratio == 1e-3) first = r.restitution;
    if (ratio == 1e3) last = r.restitution;
  }
  CHECK(lowest < first - 0.05);
  CHECK(lowest < last - 0.05);
  CHECK(lowest_ratio > 1e-3);
  CHECK(lowest_ratio < 1e3);
}
