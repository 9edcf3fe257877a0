// verification.md item 5: oblique impacts with friction never create kinetic energy.
//
// A sphere meets a rigid flat wall, or an equal sphere, with relative speed v at an angle theta from the
// contact normal (normal component v cos theta, tangential v sin theta), theta = 0 ... 89 degrees,
// friction mu = 0.3, for every tangential law (TMODEL 1 Coulomb, 2 Coulomb with viscous regularisation
// GAMT, 3 Mindlin spring with a Coulomb limit) and normal law (NMODEL 1 elastic Hertz, 2 Hertz with
// restitution damping, COR 0.8). Closed forms used (rigid-body impact theory, Maw, Barber and Fawcett,
// Wear 38 (1976) 101; Brilliantov and Poeschel 2004, ch. 3; Thornton et al., Powder Technol. 233 (2013)):
//   kinetic energy T = sum 1/2 m v^2 + 1/2 I omega^2, I = 2/5 m r^2;
//   a passive contact (elastic normal spring, dissipative or elastic-with-limit tangential force) can only
//   take energy: T_after <= T_before. Asserted to 1e-9 relative for every case.
//   Without friction the contact force is central: the tangential relative velocity is unchanged and,
//   with NMODEL 1, T_after = T_before (asserted within 1e-4; the residual is the time integrator's).
//   The ledger: what T lost is what the contacts dissipated,
//   |T_before - T_after - (e_*_normal + e_*_friction)| < 1e-3 T_before, and e_balance ~ 0.
// Sphere-sphere: the spheres are placed so that their line of centres is along z when they touch; while
// in contact it turns by ~ v_t t_c / (2 r) ~ 3e-3 rad, so without friction the tangential relative velocity
// in the fixed frame changes by O(v_n * 3e-3): there the conserved quantity checked is the relative
// angular momentum (r_B - r_A) x (v_B - v_A) (central force), and the spins stay zero.
// Time step: the elastic Hertz impact under velocity Verlet itself ends with an energy error of either
// sign ~ (dt / t_c)^2.5 (up to 7e-5 at the production step dt = 1e-7 s, 50 steps per contact; 5e-10 at
// dt = 1e-9 s), independent of friction. The 1e-9 bound on the gain is therefore checked at dt = 1e-9 for
// NMODEL 1 and at dt = 1e-7 for NMODEL 2 (which loses 1.5 % or more); at the production step NMODEL 1 is
// checked against the same impact without friction: friction must not add energy to it.
// Measured: largest KE gain +1.9e-10 (wall) and +2.4e-10 (pair), both at 0 deg where friction does not act;
// with friction acting (15-89 deg) KE_after(mu) - KE_after(0) <= -6.1e-3 KE_before at the production step;
// the ledger's friction entry is never negative; ledger error <= 6e-8 (wall) / 1.5e-7 (pair) at dt = 1e-9,
// <= 4.5e-6 (wall) / 1.3e-5 (pair) with NMODEL 2 at dt = 1e-7; without friction |KE change| <= 7.0e-5
// (wall) / 3.7e-5 (pair) at dt = 1e-7, the wall's tangential velocity unchanged exactly, the pair's relative
// angular momentum to 2e-14, no spin.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/sphere.h"
#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::Vec3;
using pdamp::test::box_deck;
using pdamp::test::DeckRun;
using pdamp::test::num;

namespace {

constexpr double kRho = 7860.0, kR = 0.001, kSpeed = 1.0, kGap = 1e-9;
// The production step (the automatic one is 1.08e-7 s here: 50 steps per wall contact) and a fine step.
constexpr double kDt = 1e-7, kFineDt = 1e-9;
constexpr double kAngles[] = {0, 15, 30, 45, 60, 75, 85, 89};

double kinetic(const Vec3& v, const Vec3& omega) {
  const double m = pdamp::sphere_mass(kRho, kR);
  return 0.5 * m * v.squaredNorm() + 0.5 * (0.4 * m * kR * kR) * omega.squaredNorm();
}

struct Impact {
  double ke_before = 0, ke_after = 0, dissipated = 0, balance = 0;
  double friction = 0;  // the ledger's friction entry (energy the tangential law dissipated)
  Vec3 tangential_before = Vec3::Zero(), tangential_after = Vec3::Zero();  // relative velocity, x and y
  Vec3 angular_before = Vec3::Zero(), angular_after = Vec3::Zero();        // (r_B - r_A) x (v_B - v_A)
  double spin_after = 0;                                                   // largest |omega| r after
  int steps_in_contact = 0;
};

std::string contact_card(double mu, int tmodel, int nmodel, double dt) {
  // GAMT = 0.2 m_slip / dt with the pair's m_slip = m / 7 (the wall's is m / 3.5): a stable, monotone
  // explicit viscous force, as large as the step allows.
  const double m = pdamp::sphere_mass(kRho, kR);
  return "*CONTACT_PARTICLE\n" + num(mu) + ", " + num(mu) + ", " + std::to_string(tmodel) + ", " +
         num(0.2 * m / 7.0 / dt) + ", " + std::to_string(nmodel) + ", " + (nmodel == 2 ? "0.8" : "1.0") +
         "\n*CONTROL_TIMESTEP\n" + num(dt) + ", 1.0\n*CONTROL_TERMINATION\n1.0\n";
}

// Steps until the contact has opened again.
template <typename Overlap>
void run_impact(DeckRun& run, Impact& r, Overlap overlap) {
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    run->step();
    const double d = overlap();
    if (d > 0) {
      touched = true;
      ++r.steps_in_contact;
    }
    if (touched && d <= 0) break;
  }
}

Impact wall_impact(double theta_deg, double mu, int tmodel, int nmodel, double dt) {
  const double theta = theta_deg * M_PI / 180.0;
  const double vt = kSpeed * std::sin(theta), vn = kSpeed * std::cos(theta);
  // Floor at z = 0; the sphere starts kGap above it.
  const std::string deck = box_deck("*NODE\n2, 0.0, 0.0, " + num(kR + kGap) + "\n*PARTICLE_SPHERE\n2, 1, " + num(kR) +
                                        "\n*INITIAL_VELOCITY_NODE\n2, " + num(vt) + ", 0.0, " + num(-vn) +
                                        ", 0.0, 0.0, 0.0\n" + contact_card(mu, tmodel, nmodel, dt),
                                    "-0.1, -0.1, 0.0, 0.1, 0.1, 0.2");
  DeckRun run(deck);
  Impact r;
  r.ke_before = kinetic(run.v(2), run.omega(2));
  r.tangential_before = Vec3(run.v(2).x(), run.v(2).y(), 0.0);
  run_impact(run, r, [&] { return kR - run.x(2).z(); });
  r.ke_after = kinetic(run.v(2), run.omega(2));
  r.tangential_after = Vec3(run.v(2).x(), run.v(2).y(), 0.0);
  r.spin_after = run.omega(2).norm() * kR;
  const pdamp::EnergyLedger e = run->energy();
  r.dissipated = e.e_pw_normal + e.e_pw_friction;
  r.friction = e.e_pw_friction;
  r.balance = e.balance();
  return r;
}

Impact pair_impact(double theta_deg, double mu, int tmodel, int nmodel, double dt) {
  const double theta = theta_deg * M_PI / 180.0;
  const double vt = kSpeed * std::sin(theta), vn = kSpeed * std::cos(theta);
  // Sphere 2 below, sphere 3 above, approaching with v_2 - v_3 = (vt, 0, vn); lined up along z when they touch.
  const double t_touch = kGap / vn, half = 0.5 * (2 * kR + kGap);
  const std::string deck = box_deck("*NODE\n2, " + num(-0.5 * vt * t_touch) + ", 0.0, " + num(-half) + "\n3, " +
                                    num(0.5 * vt * t_touch) + ", 0.0, " + num(half) + "\n*PARTICLE_SPHERE\n2, 1, " +
                                    num(kR) + "\n3, 1, " + num(kR) + "\n*INITIAL_VELOCITY_NODE\n2, " + num(0.5 * vt) +
                                    ", 0.0, " + num(0.5 * vn) + ", 0.0, 0.0, 0.0\n3, " + num(-0.5 * vt) + ", 0.0, " +
                                    num(-0.5 * vn) + ", 0.0, 0.0, 0.0\n" + contact_card(mu, tmodel, nmodel, dt));
  DeckRun run(deck);
  Impact r;
  auto relative = [&] { return Vec3(run.v(2) - run.v(3)); };
  r.ke_before = kinetic(run.v(2), run.omega(2)) + kinetic(run.v(3), run.omega(3));
  r.tangential_before = Vec3(relative().x(), relative().y(), 0.0);
  r.angular_before = (run.x(3) - run.x(2)).cross(run.v(3) - run.v(2));
  run_impact(run, r, [&] { return 2 * kR - (run.x(3) - run.x(2)).norm(); });
  r.ke_after = kinetic(run.v(2), run.omega(2)) + kinetic(run.v(3), run.omega(3));
  r.tangential_after = Vec3(relative().x(), relative().y(), 0.0);
  r.angular_after = (run.x(3) - run.x(2)).cross(run.v(3) - run.v(2));
  r.spin_after = std::max(run.omega(2).norm(), run.omega(3).norm()) * kR;
  const pdamp::EnergyLedger e = run->energy();
  r.dissipated = e.e_pp_normal + e.e_pp_friction;
  r.friction = e.e_pp_friction;
  r.balance = e.balance();
  return r;
}

Impact impact(bool pair, double theta, double mu, int tmodel, int nmodel, double dt) {
  return pair ? pair_impact(theta, mu, tmodel, nmodel, dt) : wall_impact(theta, mu, tmodel, nmodel, dt);
}

}  // namespace

TEST_CASE("Oblique impacts with friction never gain kinetic energy, and the ledger accounts for the loss",
          "[verification][oblique]") {
  // NMODEL 2 at the production step; NMODEL 1 (elastic) at the fine step, where the time integrator's own
  // error of an elastic Hertz impact, ~ (dt / t_c)^2.5 and of either sign (up to 7e-5 at the production
  // step, 5e-10 at the fine one: the last test case), is below the tolerance, so a gain above 1e-9 could
  // only come from friction.
  for (bool pair : {false, true})
    for (int nmodel : {1, 2})
      for (int tmodel : {1, 2, 3}) {
        const double dt = nmodel == 1 ? kFineDt : kDt;
        double worst_gain = -1e300, worst_ledger = 0.0, worst_balance = 0.0, least_friction = 1e300;
        for (double theta : kAngles) {
          const Impact r = impact(pair, theta, 0.3, tmodel, nmodel, dt);
          const double friction = r.friction / r.ke_before;
          least_friction = std::min(least_friction, friction);
          const double gain = (r.ke_after - r.ke_before) / r.ke_before;
          const double ledger = std::abs(r.ke_before - r.ke_after - r.dissipated) / r.ke_before;
          const double balance = std::abs(r.balance) / r.ke_before;
          worst_gain = std::max(worst_gain, gain);
          worst_ledger = std::max(worst_ledger, ledger);
          worst_balance = std::max(worst_balance, balance);
          INFO((pair ? "sphere-sphere" : "sphere-wall")
               << ", NMODEL " << nmodel << ", TMODEL " << tmodel << ", " << theta
               << " deg: KE after/before - 1 = " << gain << ", ledger error " << ledger << ", balance " << balance
               << ", " << r.steps_in_contact << " steps in contact");
          CHECK(r.steps_in_contact > 10);
          CHECK(gain <= 1e-9);
          CHECK(ledger < 1e-3);
          CHECK(balance < 1e-3);
          CHECK(friction >= -1e-9);  // the tangential law takes energy, never gives it
        }
        std::printf(
            "oblique, mu 0.3, %s, NMODEL %d, TMODEL %d, dt %.0e: largest (KE_after - KE_before)/KE_before"
            " %+.3e, ledger error %.3e, |balance| %.3e, least friction dissipation %+.3e (relative to KE_before)\n",
            pair ? "sphere-sphere" : "sphere-wall ", nmodel, tmodel, dt, worst_gain, worst_ledger, worst_balance,
            least_friction);
      }
}

TEST_CASE("Oblique impacts at the production step: friction adds no energy to the elastic impact",
          "[verification][oblique]") {
  // At dt = 1e-7 the elastic Hertz impact itself ends with a small integration error (COR 1 within 1e-4,
  // verification item 1). Friction must not add to it: the KE after a frictional impact is at most the KE
  // after the same impact without friction (for the wall the normal motion is the same in both), and the
  // ledger's friction entry is not negative.
  for (bool pair : {false, true})
    for (int nmodel : {1, 2})
      for (int tmodel : {1, 2, 3}) {
        double worst = -1e300;  // over the angles where friction acts (at 0 deg the two runs are the same)
        double least_friction = 1e300;
        for (double theta : kAngles) {
          const Impact frictional = impact(pair, theta, 0.3, tmodel, nmodel, kDt);
          const Impact smooth = impact(pair, theta, 0.0, tmodel, nmodel, kDt);
          const double excess = (frictional.ke_after - smooth.ke_after) / frictional.ke_before;
          const double friction = frictional.friction / frictional.ke_before;
          if (theta > 0) worst = std::max(worst, excess);
          least_friction = std::min(least_friction, friction);
          INFO((pair ? "sphere-sphere" : "sphere-wall")
               << ", NMODEL " << nmodel << ", TMODEL " << tmodel << ", " << theta
               << " deg: (KE_after(mu) - KE_after(0)) / KE_before = " << excess << ", friction entry " << friction);
          CHECK(excess <= 1e-9);
          CHECK(friction >= -1e-9);
        }
        std::printf(
            "oblique, production step, NMODEL %d, %s, TMODEL %d: largest (KE_after(mu 0.3) - KE_after(mu 0))"
            " / KE_before over 15-89 deg %+.3e, least friction dissipation %+.3e\n",
            nmodel, pair ? "sphere-sphere" : "sphere-wall ", tmodel, worst, least_friction);
      }
}

TEST_CASE("Oblique impacts without friction: elastic, tangential velocity unchanged, ledger balanced",
          "[verification][oblique]") {
  for (double dt : {kDt, kFineDt})
    for (bool pair : {false, true})
      for (int tmodel : {1, 2, 3}) {
        double worst_energy = 0.0, worst_tangential = 0.0, worst_angular = 0.0, worst_spin = 0.0, worst_ledger = 0.0;
        for (double theta : kAngles) {
          const Impact r = impact(pair, theta, 0.0, tmodel, 1, dt);
          const double energy = std::abs(r.ke_after - r.ke_before) / r.ke_before;
          const double tangential = (r.tangential_after - r.tangential_before).norm() / kSpeed;
          const double angular = (r.angular_after - r.angular_before).norm() / (2 * kR * kSpeed);
          const double ledger = std::abs(r.ke_before - r.ke_after - r.dissipated) / r.ke_before;
          worst_energy = std::max(worst_energy, energy);
          worst_tangential = std::max(worst_tangential, tangential);
          worst_angular = std::max(worst_angular, angular);
          worst_spin = std::max(worst_spin, r.spin_after / kSpeed);
          worst_ledger = std::max(worst_ledger, ledger);
          INFO((pair ? "sphere-sphere" : "sphere-wall")
               << ", TMODEL " << tmodel << ", dt " << dt << ", " << theta << " deg: |KE after/before - 1| = " << energy
               << ", tangential change / v " << tangential << ", angular momentum change " << angular);
          CHECK(energy < (dt == kFineDt ? 1e-9 : 1e-4));
          CHECK(ledger < 1e-3);
          CHECK(r.spin_after == 0.0);
          if (pair)
            CHECK(angular < 1e-12);
          else
            CHECK(tangential < 1e-12);
        }
        std::printf(
            "oblique, no friction, NMODEL 1, %s, TMODEL %d, dt %.0e: largest |KE change| %.3e, tangential"
            " velocity change %.3e v, relative angular momentum change %.3e, spin %.3e, ledger error %.3e\n",
            pair ? "sphere-sphere" : "sphere-wall ", tmodel, dt, worst_energy, worst_tangential, worst_angular,
            worst_spin, worst_ledger);
      }
}
