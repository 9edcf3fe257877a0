// verification.md item 4a: the adaptive step (DTADAPT 1). At each list build the step is the
// automatic step at the ladder speed just above the fastest listed contact's relative speed times
// VMARGIN, whatever VMAX (or its estimate) said: a pessimistic VMAX no longer shortens the step and
// an optimistic one no longer lengthens it, and the impact it then steps still matches Hertz's
// closed form (Johnson 1985, 11.4) within 0.5 %. A restart continues the adapted step bit for bit.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "core/sphere.h"
#include "deck/deck_reader.h"
#include "support/run_deck.h"

using pdamp::test::box_deck;
using pdamp::test::DeckRun;

namespace {

constexpr double kRho = 7860.0, kE = 1.93e11, kNu = 0.29, kR = 0.001;

// A 1 mm steel sphere 0.5 mm above the box floor (z = -0.1), falling at 0.5 m/s; no gravity. At
// these speeds the contact time, not the Rayleigh time, sets the automatic step.
std::string wall_impact(double vmax, int adapt) {
  return box_deck(
      "*NODE\n2, 0.0, 0.0, -0.0985\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n*CONTROL_PARTICLE\n" +
      std::to_string(vmax) + ", 0.0, " + std::to_string(adapt) + ", 1.5\n*CONTROL_TERMINATION\n1.0\n");
}

struct Impact {
  double peak_overlap = 0.0, contact_time = 0.0, restitution = 0.0;
  double largest_step_in_contact = 0.0;
};

Impact impact_on_floor(DeckRun& run) {
  Impact r;
  auto overlap = [&] { return kR - (run.x(2).z() + 0.1); };
  double prev = overlap(), t_prev = run->time(), t_start = -1.0;
  for (int k = 0; k < 1000000; ++k) {
    run->step();
    const double d = overlap();
    if (d > 0 && prev <= 0) t_start = t_prev + (run->time() - t_prev) * (-prev) / (d - prev);
    if (d > 0) {
      r.peak_overlap = std::max(r.peak_overlap, d);
      r.largest_step_in_contact = std::max(r.largest_step_in_contact, run->dt());
    }
    if (d <= 0 && prev > 0) {
      r.contact_time = t_prev + (run->time() - t_prev) * prev / (prev - d) - t_start;
      break;
    }
    prev = d;
    t_prev = run->time();
  }
  r.restitution = run.v(2).norm() / 0.5;
  return r;
}

void check_hertz_wall_impact(const Impact& r) {
  const double m = pdamp::sphere_mass(kRho, kR), e_star = kE / (1.0 - kNu * kNu), v = 0.5;
  const double d_max = std::pow(15.0 * m * v * v / (16.0 * e_star * std::sqrt(kR)), 0.4);
  const double t_c = 2.868 * std::pow(m * m / (kR * e_star * e_star * v), 0.2);
  CHECK(r.peak_overlap == Approx(d_max).epsilon(0.005));
  CHECK(r.contact_time == Approx(t_c).epsilon(0.005));
  CHECK(std::abs(r.restitution - 1.0) < 1e-4);
}

}  // namespace

TEST_CASE("adaptive step: the step of the measured speed, whether VMAX is pessimistic or optimistic",
          "[verification][time step]") {
  // Measured 0.5 m/s x VMARGIN 1.5 = 0.75: both ladders (1/8 to 128 x VMAX in steps of sqrt 2) have
  // a rung at 1 m/s, the first at or above it. The step there is the automatic step at VMAX 1.
  DeckRun reference(wall_impact(1.0, 0));
  REQUIRE(reference.step.governs == "contact time");
  const double step_at_1 = reference.step.dt;
  for (double vmax : {8.0, 0.0625}) {
    INFO("VMAX " << vmax);
    DeckRun fixed(wall_impact(vmax, 0));
    DeckRun adaptive(wall_impact(vmax, 1));
    CHECK(fixed.step.dt / step_at_1 == Approx(std::pow(vmax, -0.2)).epsilon(1e-9));  // Hertz: T ~ v^(-1/5)
    CHECK(adaptive->dt() == Approx(step_at_1).epsilon(1e-12));  // chosen at the build before the first step
    REQUIRE(adaptive->step_changes().size() == 1);
    CHECK(adaptive->step_changes()[0].measured_speed == Approx(0.5).epsilon(1e-12));
    CHECK(adaptive->step_changes()[0].rung_speed == Approx(1.0).epsilon(1e-12));
    const Impact r = impact_on_floor(adaptive);
    CHECK(r.largest_step_in_contact <= step_at_1 * (1 + 1e-12));
    check_hertz_wall_impact(r);
  }
}

TEST_CASE("adaptive step: refused with a fixed DTINIT", "[verification][time step]") {
  pdamp::test::TempDir dir;
  const std::string text = wall_impact(1.0, 1);
  const std::string with_dtinit = text.substr(0, text.rfind("*END")) + "*CONTROL_TIMESTEP\n1.0e-8\n*END\n";
  const pdamp::Model model = pdamp::read_deck(dir.write("dtinit.k", with_dtinit));
  try {
    pdamp::choose_time_step(model);
    FAIL("DTADAPT 1 with DTINIT was accepted");
  } catch (const pdamp::InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("CONTROL_PARTICLE") != std::string::npos);
    CHECK(what.find("DTADAPT") != std::string::npos);
    CHECK(what.find("DTINIT") != std::string::npos);
  }
}

TEST_CASE("adaptive step: a restart continues the adapted step bit for bit", "[verification][time step]") {
  // A sphere dropped 4 mm onto the floor: the step grows at rest, shrinks as it lands at 0.28 m/s
  // and grows again as it leaves the floor; the restart falls between the changes.
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.095\n*PARTICLE_SPHERE\n2, 1, 0.001\n*LOAD_BODY_GRAVITY\n0.0, 0.0, -9.81\n"
      "*CONTROL_PARTICLE\n1.0, 0.0, 1\n*CONTROL_TERMINATION\n1.0\n");
  DeckRun whole(deck), first(deck), second(deck);
  for (int k = 0; k < 200000; ++k) whole->step();
  for (int k = 0; k < 100000; ++k) first->step();
  second->restore_state(first->save_state());
  for (int k = 0; k < 100000; ++k) second->step();
  CHECK(whole->step_changes().size() >= 3);
  CHECK(second->dt() == whole->dt());
  CHECK(second->time() == whole->time());
  const bool same_x = second.x(2) == whole.x(2), same_v = second.v(2) == whole.v(2);
  INFO("z " << second.x(2).z() << " vs " << whole.x(2).z() << ", vz " << second.v(2).z() << " vs " << whole.v(2).z());
  CHECK(same_x);
  CHECK(same_v);
}
