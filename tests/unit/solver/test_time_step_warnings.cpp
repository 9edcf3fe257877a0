// The warning of a step that resolves the shortest contact in fewer than 20 steps (issue 12 item 5):
// DTINIT, or TSSFAC above 2.5, named with the contact and the step that would do.
#include <catch2/catch.hpp>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "deck/deck_reader.h"
#include "solver/time_step.h"
#include "support/run_deck.h"
#include "support/temp_deck.h"

using pdamp::test::box_deck;

namespace {

// Two steel spheres of 1 mm at rest in the box, VMAX 0.5 m/s; `controls` adds *CONTROL_TIMESTEP.
pdamp::TimeStepChoice step_of(const std::string& controls) {
  pdamp::test::TempDir dir;
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, 0.0\n3, 0.0, 0.0, 0.01\n*PARTICLE_SPHERE\n2, 1, 0.001\n3, 1, 0.001\n"
      "*CONTROL_PARTICLE\n0.5\n*CONTROL_TERMINATION\n0.001\n" +
      controls);
  return pdamp::choose_time_step(pdamp::read_deck(dir.write("deck.k", deck)));
}

}  // namespace

TEST_CASE("time step: a DTINIT or TSSFAC that gives a contact fewer than 20 steps is warned of", "[unit][time step]") {
  const pdamp::TimeStepChoice automatic = step_of("");
  REQUIRE(automatic.contact_time > 0.0);
  CHECK(automatic.warnings.empty());  // 50 steps per contact
  const double contact = automatic.contact_time;

  SECTION("DTINIT of 10 steps per contact: warned, with the contact and the step that would do") {
    const pdamp::TimeStepChoice coarse = step_of("*CONTROL_TIMESTEP\n" + pdamp::format_real(contact / 10) + ",\n");
    REQUIRE(coarse.warnings.size() == 1);
    const std::string& w = coarse.warnings[0];
    INFO(w);
    CHECK(w.find("a sphere of part 1 (radius 0.001) and the wall of cavity 1") !=
          std::string::npos);  // the rigid wall: stiffer
    CHECK(w.find("only 10 steps") != std::string::npos);
    CHECK(w.find("(DTINIT)") != std::string::npos);
    CHECK(w.find("need a step of " + pdamp::format_significant(contact / 20) + " or less") != std::string::npos);
    CHECK(w.find("at TSSFAC 1: " + pdamp::format_significant(automatic.dt)) != std::string::npos);
  }
  SECTION("DTINIT of 25 steps per contact: no warning") {
    CHECK(step_of("*CONTROL_TIMESTEP\n" + pdamp::format_real(contact / 25) + ",\n").warnings.empty());
  }
  SECTION("TSSFAC 3 (50 / 3 steps per contact): warned; TSSFAC 2 (25 steps): not") {
    const pdamp::TimeStepChoice scaled = step_of("*CONTROL_TIMESTEP\n0.0, 3.0\n");
    REQUIRE(scaled.warnings.size() == 1);
    CHECK(scaled.warnings[0].find("TSSFAC") != std::string::npos);
    CHECK(scaled.warnings[0].find("only 16.7 steps") != std::string::npos);
    CHECK(step_of("*CONTROL_TIMESTEP\n0.0, 2.0\n").warnings.empty());
  }
}

namespace {

// One steel sphere of radius `radius` and modulus `youngs` in a cube of 100 radii, for `end_time`.
std::string extreme_deck(double radius, double youngs, double end_time) {
  const std::string r = pdamp::format_real(radius), side = pdamp::format_real(100 * radius);
  return "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
         "*MAT_ELASTIC\n1, 7860.0, " +
         pdamp::format_real(youngs) +
         ", 0.29\n*MAT_RIGID\n2, 7860.0\n*PART\nballs\n1, 0, 1\nwalls\n2, 0, 2\n*CAVITY_BOX\n1, 1, 2, 0, 0, 0, " +
         side + ", " + side + ", " + side + "\n*PARTICLE_GENERATE\n1, 1, 1, " + r + ", 7\n*CONTROL_PARTICLE\n1.0\n" +
         "*CONTROL_TERMINATION\n" + pdamp::format_real(end_time) + ",\n*END\n";
}

}  // namespace

TEST_CASE(
    "time step: extreme but legal values give an answer at once: the steps counted, days warned of, a lifetime "
    "refused",
    "[unit][time step]") {
  pdamp::test::TempDir dir;
  auto choose = [&](double radius, double youngs, double end_time) {
    return pdamp::choose_time_step(pdamp::read_deck(dir.write("deck.k", extreme_deck(radius, youngs, end_time))));
  };
  // E = 1e15 for 1 ms: a step of 3e-9 (the Rayleigh time), some 3e5 steps, no warning.
  const pdamp::TimeStepChoice stiff = choose(0.001, 1e15, 1e-3);
  CHECK(stiff.steps == Approx(1e-3 / stiff.dt).epsilon(1e-6));
  CHECK(stiff.warnings.empty());
  // For 100 s it is some 3e10 steps: warned, with the count.
  const pdamp::TimeStepChoice days = choose(0.001, 1e15, 100.0);
  REQUIRE(days.warnings.size() == 1);
  CHECK_THAT(days.warnings[0],
             Catch::StartsWith("the run needs " + pdamp::format_significant(days.steps, 3) + " steps of ") &&
                 Catch::Contains("e+10 steps of"));
  // R = 1e-9 m for 1 s: 1e12 steps and more are refused at ENDTIM's line.
  try {
    choose(1e-9, 1.93e11, 1.0);
    FAIL("not refused");
  } catch (const pdamp::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("*CONTROL_TERMINATION: field ENDTIM: the run would need") &&
                             Catch::Contains("beyond the 1e+12 a double's time can count"));
  }
}
