// verification.md item 4: Coulomb friction. A sphere with no spin, launched sliding at v0 on a flat
// wall under gravity, starts rolling after t* = 2 v0 / (7 mu g) at v* = 5/7 v0.
//
// Closed form (rigid-body mechanics of a uniform sphere, e.g. Goldsmith, Impact, 1960; Brilliantov and
// Poeschel, Kinetic Theory of Granular Gases, 2004): while the contact point slips the kinetic friction
// force is mu m g against the slip, so
//   m dv/dt = -mu m g,   I domega/dt = r mu m g,   I = 2/5 m r^2.
// The contact point sits at -r z_hat from the centre (wall below, normal +z), so its velocity is
//   v + omega x (-r z_hat) = (v_x - r omega_y, v_y + r omega_x, v_z),
// i.e. the slip is s = v_x - r omega_y (rolling in +x has omega_y = +v_x / r > 0). Then
//   ds/dt = -mu g - r^2 mu m g / I = -7/2 mu g   =>   s = 0 at t* = 2 v0 / (7 mu g),
//   v(t*) = v0 - mu g t* = 5/7 v0   (equivalently: angular momentum about the contact point is conserved,
//   m v0 r = m v r + I v / r).
// pdamp's contact arm is r - delta (delta ~ 1e-9 m here), which changes v* by ~1e-6 relative; the slip
// measured below uses that arm, s = v_x - (r - delta) omega_y.
//
// The sphere starts resting at its static Hertz overlap, m g = 4/3 E* sqrt(R) d^(3/2) with the rigid
// wall's E* = E / (1 - nu^2), so the normal force does not oscillate. The rolling onset is the
// (linearly interpolated) time at which |s| falls below 1e-4 v0; s falls linearly, so that threshold
// biases t* by -1e-4 (and v there by +0.4e-4). Asserted: t* and v* within 1 %, and the speed constant to
// 1e-3 v0 over a rolling phase (from 1.02 t* to 2 t*; no stick-slip chatter), with the slip below 1e-4 v0.
// Measured (dt = 1e-7 s, v0 = 0.1 m/s, mu = 0.3; TMODEL 1 along x and at 30 deg, TMODEL 2 with GAMT 20):
//   onset error -9.8e-5 (the threshold's bias), final speed error -6.3e-7 (the arm r - delta), rolling
//   speed spread 0 (exactly), slip in the rolling phase < 1e-15 v0, motion across the launch line < 2e-12 v0.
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

constexpr double kRho = 7860.0, kE = 1.93e11, kNu = 0.29, kR = 0.001, kG = 9.81;

struct RollingResult {
  double onset = -1.0;  // time slip fell below the threshold
  double speed_at_onset = 0.0;
  double final_speed = 0.0;
  double speed_min = 1e300, speed_max = -1e300;  // over the rolling phase
  double worst_slip = 0.0;                       // largest |slip| over the rolling phase
  double worst_sideways = 0.0;                   // largest velocity across the launch direction, whole run
  std::string law;                               // the solver's description of its contact laws
};

// Launched at v0 along `direction` (a unit vector in the floor's plane).
RollingResult roll(int tmodel, double mu, double v0, double gamt, const Vec3& direction) {
  const double m = pdamp::sphere_mass(kRho, kR);
  const double e_star = kE / (1.0 - kNu * kNu);
  const double d_static = std::pow(3.0 * m * kG / (4.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  const double dt = 1e-7;
  const Vec3 v_start = v0 * direction, x_start = -0.09 * direction;
  // Floor of the box at z = 0 so the tiny overlap is represented to ~1e-10 relative.
  const std::string deck =
      box_deck("*NODE\n2, " + num(x_start.x()) + ", " + num(x_start.y()) + ", " + num(kR - d_static) +
                   "\n*PARTICLE_SPHERE\n2, 1, " + num(kR) + "\n*INITIAL_VELOCITY_NODE\n2, " + num(v_start.x()) + ", " +
                   num(v_start.y()) + ", 0.0, 0.0, 0.0, 0.0\n*LOAD_BODY_GRAVITY\n0.0, 0.0, " + num(-kG) +
                   "\n*CONTACT_PARTICLE\n" + num(mu) + ", " + num(mu) + ", " + std::to_string(tmodel) + ", " +
                   num(gamt) + ", 1, 1.0\n*CONTROL_TIMESTEP\n" + num(dt) + ", 1.0\n*CONTROL_TERMINATION\n1.0\n",
               "-0.1, -0.1, 0.0, 0.1, 0.1, 0.2");
  DeckRun run(deck);
  REQUIRE(run->dt() == dt);
  RollingResult r;
  r.law = run->law_description();
  // The slip of the contact point as pdamp sees it, v + omega x (-(r - delta) z_hat): its lever arm is
  // r - delta, with delta = r - z the overlap. Along x this is v_x - (r - delta) omega_y.
  auto slip = [&] {
    const Vec3 u = run.v(2) + run.omega(2).cross(Vec3(0.0, 0.0, -run.x(2).z()));
    return std::hypot(u.x(), u.y());  // its tangential part (u_z is the normal overlap rate)
  };
  auto speed = [&] { return run.v(2).dot(direction); };
  auto sideways = [&] { return std::abs(run.v(2).x() * direction.y() - run.v(2).y() * direction.x()); };
  const double threshold = 1e-4 * v0;
  const double t_star = 2.0 * v0 / (7.0 * mu * kG);
  double s_prev = slip(), t_prev = run->time(), v_prev = speed();
  while (run->time() < 1.5 * t_star) {
    run->step();
    r.worst_sideways = std::max(r.worst_sideways, sideways());
    const double s = slip();
    if (s < threshold) {
      const double w = (s_prev - threshold) / (s_prev - s);
      r.onset = t_prev + w * (run->time() - t_prev);
      r.speed_at_onset = v_prev + w * (speed() - v_prev);
      break;
    }
    s_prev = s;
    t_prev = run->time();
    v_prev = speed();
  }
  if (r.onset < 0) return r;
  // The rolling phase: from just after the onset to twice the onset time.
  const double t_end = 2.0 * r.onset;
  while (run->time() < 1.02 * r.onset) run->step();
  while (run->time() < t_end) {
    run->step();
    r.speed_min = std::min(r.speed_min, speed());
    r.speed_max = std::max(r.speed_max, speed());
    r.worst_slip = std::max(r.worst_slip, slip());
    r.worst_sideways = std::max(r.worst_sideways, sideways());
  }
  r.final_speed = speed();
  return r;
}

void check_rolling(int tmodel, double gamt, const Vec3& direction) {
  const double mu = 0.3, v0 = 0.1;
  const double t_star = 2.0 * v0 / (7.0 * mu * kG), v_star = 5.0 / 7.0 * v0;
  const RollingResult r = roll(tmodel, mu, v0, gamt, direction);
  REQUIRE(r.onset > 0);
  const double onset_error = r.onset / t_star - 1.0, speed_error = r.final_speed / v_star - 1.0;
  const double onset_speed_error = r.speed_at_onset / v_star - 1.0;
  const double spread = (r.speed_max - r.speed_min) / v0;
  std::printf(
      "Coulomb rolling, TMODEL %d (GAMT %g), launched along (%.3f, %.3f): onset %.6e s vs 2 v0/(7 mu g) = %.6e s"
      " (error %+.3e); speed at onset error %+.3e; final speed %.6e vs 5/7 v0 = %.6e (error %+.3e);"
      " rolling speed spread %.3e v0, largest slip %.3e v0, sideways %.3e v0\n",
      tmodel, gamt, direction.x(), direction.y(), r.onset, t_star, onset_error, onset_speed_error, r.final_speed,
      v_star, speed_error, spread, r.worst_slip / v0, r.worst_sideways / v0);
  INFO("TMODEL " << tmodel << ": " << r.law);
  CHECK(r.law == (tmodel == 1 ? "Hertz, Coulomb friction" : "Hertz, Coulomb friction with viscous regularisation"));
  CHECK(std::abs(onset_error) < 0.01);
  CHECK(std::abs(onset_speed_error) < 0.01);
  CHECK(std::abs(speed_error) < 0.01);
  CHECK(spread < 1e-3);
  CHECK(r.worst_slip < 1e-4 * v0);
  CHECK(r.worst_sideways < 1e-9 * v0);  // round-off only
}

}  // namespace

TEST_CASE("Coulomb friction (TMODEL 1): a sliding sphere starts rolling at 2 v0/(7 mu g) with 5/7 v0",
          "[verification][friction]") {
  check_rolling(1, 0.0, Vec3::UnitX());
  // Launched at 30 degrees in the floor's plane: the same, with the spin about the matching axis.
  check_rolling(1, 0.0, Vec3(std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0));
}

TEST_CASE("Viscous-regularised Coulomb (TMODEL 2, large GAMT): a sliding sphere starts rolling at 2 v0/(7 mu g)",
          "[verification][friction]") {
  // GAMT = 20 N s/m: the regularisation acts only below a slip of mu m g / GAMT ~ 5e-6 m/s (5e-5 v0), and
  // GAMT dt / m_slip ~ 0.2 (m_slip = m / 3.5) keeps the explicit viscous force monotone.
  check_rolling(2, 20.0, Vec3::UnitX());
}
