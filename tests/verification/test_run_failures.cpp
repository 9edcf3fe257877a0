// A run that goes wrong stops with the reason, naming the particle (issue 12 item 5): an impact far
// faster than the step was made for overlaps past 5 % of a radius.
#include <catch2/catch.hpp>
#include <string>

#include "core/error.h"
#include "support/run_deck.h"

using pdamp::test::box_deck;
using pdamp::test::DeckRun;

TEST_CASE("run failures: an impact at 400 x VMAX overlaps past the limit and stops the run, naming the particle",
          "[verification][failures]") {
  auto impact = [](const std::string& speed) {
    return box_deck("*NODE\n2, 0.0, 0.0, -0.098\n*PARTICLE_SPHERE\n2, 1, 0.001\n*INITIAL_VELOCITY_NODE\n2, 0, 0, -" +
                    speed + "\n*CONTROL_PARTICLE\n0.5\n*CONTROL_TERMINATION\n0.01\n");
  };
  DeckRun at_vmax(impact("0.5"));
  while (!at_vmax->finished()) at_vmax->step();  // the speed the step is made for: no complaint
  CHECK(at_vmax.v(2).z() > 0.0);                 // it bounced
  DeckRun fast(impact("200.0"));                 // Hertz: 13 % of the radius
  try {
    while (!fast->finished()) fast->step();
    FAIL("the run went to its end");
  } catch (const pdamp::RunError& e) {
    CHECK_THAT(e.what(), Catch::Contains("particle 2 and the wall of cavity 1 overlap by") &&
                             Catch::Contains("% of a radius (limit 5 %)"));
  }
}
