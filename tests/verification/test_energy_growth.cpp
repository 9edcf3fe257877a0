// Energy from nothing stops a run (issue 12 item 5): a mass on a spring under the central difference
// is stable for omega dt < 2, where the ledger's books close to (omega dt / 2)^2 of its largest term;
// past it the motion runs away, and the run must stop with the reason rather than write numbers.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/error.h"
#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::test::DeckRun;

namespace {

// m = 1, k = 1e6: omega = 1000 rad/s, the stable step 2 / omega = 2e-3; released at 1 m/s.
std::string spring_deck(double dt) {
  return "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 1.0e6, 0.0\n"
         "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n*INITIAL_VELOCITY_NODE\n1, 0.0, 0.0, 1.0\n*CONTROL_TIMESTEP\n" +
         pdamp::test::num(dt) + ",\n*CONTROL_TERMINATION\n4.0\n*END\n";
}

}  // namespace

TEST_CASE("energy growth: a step past the spring's stable limit stops the run at the first check, with the reason",
          "[verification][energy]") {
  DeckRun run(spring_deck(2.1e-3));
  REQUIRE(run.step.warnings.size() == 1);
  CHECK_THAT(run.step.warnings[0], Catch::Contains("at or above the springs' stable step 0.002") &&
                                       Catch::Contains("node 1 (springs of stiffness 1e+06 on mass 1)"));
  try {
    while (!run->finished()) run->step();
    FAIL("the run went to its end");
  } catch (const pdamp::RunError& e) {
    CHECK(run->steps() == pdamp::kEnergyCheckSteps);
    CHECK_THAT(e.what(), Catch::Contains("(step 100): the energy ledger grew by") &&
                             Catch::Contains("1.1025 of its largest term") && Catch::Contains("the limit 1)"));
  }
}

TEST_CASE("energy growth: just inside the stable limit the run goes to its end, its books closed to (omega dt / 2)^2",
          "[verification][energy]") {
  DeckRun run(spring_deck(1.9e-3));
  CHECK(run.step.warnings.empty());
  double largest = 0.0, created = 0.0;
  while (!run->finished()) {
    run->step();
    const pdamp::EnergyLedger e = run->energy();
    largest = std::max({largest, e.ke_structure, e.pe_springs});
    created = std::max(created, -e.balance());
  }
  CHECK(run->time() == Approx(4.0).margin(1e-3));
  // Leapfrog's energy error of a harmonic oscillator: at most (omega dt / 2)^2 of the energy.
  CHECK(created / largest == Approx(0.9025).epsilon(1e-3));
}
