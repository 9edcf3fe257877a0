// NMODEL 3, the linear spring F = KN delta: a sphere dropped on a rigid wall at speed v bounces
// with the closed forms of a half oscillation of mass m on a spring KN,
//   contact time T = pi sqrt(m / KN), peak overlap v sqrt(m / KN), restitution 1,
// and the automatic step is governed by this law's contact time: a fiftieth of the shorter contact,
// sphere on sphere (m* = m/2), so the wall contact lasts 50 sqrt(2) = 70.7 steps.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/sphere.h"
#include "support/run_deck.h"

using pdamp::test::box_deck;
using pdamp::test::DeckRun;

TEST_CASE("linear spring impact: contact time, peak overlap and restitution of a half oscillation",
          "[verification][linear]") {
  const double kn = 1e10, v = 0.5, r = 0.001;
  // The floor of the box is z = -0.1; the sphere starts 1 um above it, moving down.
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.098999\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n*CONTROL_PARTICLE\n0.5\n*CONTACT_PARTICLE\n"
      "0.0, 0.0, 1, 0.0, 3, 1.0, 1.0e10\n*CONTROL_TERMINATION\n1.0\n");
  DeckRun run(deck);
  REQUIRE(run.step.governs == "contact time");
  const double m = pdamp::sphere_mass(7860.0, r);
  const double period = M_PI * std::sqrt(m / kn);
  auto overlap = [&] { return r - (run.x(2).z() + 0.1); };
  double prev = overlap(), t_prev = run->time(), t_start = -1.0, t_end = -1.0, peak = 0.0;
  int steps_in_contact = 0;
  for (int k = 0; k < 100000 && t_end < 0; ++k) {
    run->step();
    const double d = overlap();
    if (d > 0 && prev <= 0) t_start = t_prev + (run->time() - t_prev) * (-prev) / (d - prev);
    if (d > 0) ++steps_in_contact, peak = std::max(peak, d);
    if (d <= 0 && prev > 0) t_end = t_prev + (run->time() - t_prev) * prev / (prev - d);
    prev = d;
    t_prev = run->time();
  }
  REQUIRE(t_end > 0);
  CHECK(t_end - t_start == Approx(period).epsilon(2e-3));
  CHECK(peak == Approx(v * std::sqrt(m / kn)).epsilon(2e-3));
  CHECK(run.v(2).z() == Approx(v).epsilon(1e-4));
  CHECK(run.step.contact_time == Approx(M_PI * std::sqrt(m / 2 / kn)).epsilon(1e-12));
  CHECK(run->dt() == Approx(run.step.contact_time / 50).epsilon(1e-12));
  CHECK(steps_in_contact >= 70);
  CHECK(steps_in_contact <= 71);
}
