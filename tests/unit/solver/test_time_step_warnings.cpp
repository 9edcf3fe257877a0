// The warning of a step that resolves the shortest contact in fewer than 20 steps (issue 12 item 5):
// DTINIT, or TSSFAC above 2.5, named with the contact and the step that would do.
#include <catch2/catch.hpp>
#include <string>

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
