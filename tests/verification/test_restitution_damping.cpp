// verification.md item 2: Hertz with restitution damping (NMODEL 2, the LIGGGHTS/LAMMPS form)
// returns the target COR at 0.1, 1 and 10 m/s within 1 %.
// The damping law F = k d^(3/2) + gamma(d) d' with gamma = 2 sqrt(5/6) beta sqrt(2 E* sqrt(R* d) m*)
// and LIGGGHTS' beta = -ln e / sqrt(ln^2 e + pi^2) gives exactly COR = e only when the force may go
// negative (attractive) near the end of the contact. pdamp clamps F >= 0, which alone would raise the
// COR (0.600 -> 0.632, 0.900 -> 0.902), so it calibrates beta for the clamped law. The test integrates
// the contact ODE independently in SI units (RK4, 20 000 steps per contact): with LIGGGHTS' beta and
// no clamp it returns e; with the clamp it does not; with pdamp's beta and the clamp it returns e;
// and pdamp's run returns e within 1 %.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "contact/laws/restitution_damping.h"
#include "core/sphere.h"
#include "support/run_deck.h"

using pdamp::test::box_deck;
using pdamp::test::DeckRun;

namespace {

constexpr double kRho = 7860.0, kE = 1.93e11, kNu = 0.29, kR = 0.001;

// COR of the damped Hertz contact ODE m* x'' = -F(x, x'), x the overlap.
double ode_restitution(double m, double r_eff, double e_eff, double beta, double v, bool clamp) {
  auto accel = [&](double x, double xd) {
    if (x <= 0) return 0.0;
    const double root = std::sqrt(r_eff * x);
    const double gamma = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * e_eff * root * m);
    double f = 4.0 / 3.0 * e_eff * root * x + gamma * xd;
    if (clamp && f < 0) f = 0;
    return -f / m;
  };
  const double t_c = 2.868 * std::pow(m * m / (r_eff * e_eff * e_eff * v), 0.2);
  const double h = t_c / 20000;
  double x = 0.0, xd = v;
  for (int k = 0; k < 200000 && !(x < 0 && k > 0); ++k) {
    const double k1x = xd, k1v = accel(x, xd);
    const double k2x = xd + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
    const double k3x = xd + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
    const double k4x = xd + h * k3v, k4v = accel(x + h * k3x, xd + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return -xd / v;
}

double pdamp_wall_restitution(double cor, double v) {
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.0989\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, " +
      std::to_string(-v) + "\n*CONTACT_PARTICLE\n0.0, 0.0, 1, 0.0, 2, " + std::to_string(cor) +
      "\n*CONTROL_PARTICLE\n" + std::to_string(v) + "\n*CONTROL_TERMINATION\n1.0\n");
  DeckRun run(deck);
  bool touched = false;
  for (int k = 0; k < 10000000; ++k) {
    run->step();
    const double overlap = kR - (run.x(2).z() + 0.1);
    if (overlap > 0) touched = true;
    if (touched && overlap < 0) break;
  }
  return run.v(2).z() / v;
}

}  // namespace

TEST_CASE("Hertz with restitution damping returns the target COR", "[verification][restitution]") {
  const double m = pdamp::sphere_mass(kRho, kR);
  const double e_eff = kE / (1 - kNu * kNu);
  for (double cor : {0.6, 0.9}) {
    const double beta_free = -std::log(cor) / std::sqrt(std::log(cor) * std::log(cor) + M_PI * M_PI);
    const double beta_clamped = pdamp::clamped_damping_beta(cor);
    CHECK(pdamp::unclamped_damping_beta(cor) == Approx(beta_free));
    for (double v : {0.1, 1.0, 10.0}) {
      INFO("target COR " << cor << " at " << v << " m/s");
      const double unclamped = ode_restitution(m, kR, e_eff, beta_free, v, false);
      const double clamp_only = ode_restitution(m, kR, e_eff, beta_free, v, true);
      const double calibrated = ode_restitution(m, kR, e_eff, beta_clamped, v, true);
      const double measured = pdamp_wall_restitution(cor, v);
      std::printf(
          "NMODEL 2: target %.3f at %5.1f m/s: pdamp %.5f; ODE: free beta unclamped %.5f, clamped %.5f;"
          " calibrated beta clamped %.5f\n",
          cor, v, measured, unclamped, clamp_only, calibrated);
      CHECK(unclamped == Approx(cor).epsilon(0.002));
      CHECK(clamp_only > cor * 1.001);  // the clamp alone raises the COR
      CHECK(calibrated == Approx(cor).epsilon(0.002));
      CHECK(measured == Approx(cor).epsilon(0.01));
    }
  }
}
