// *NODE's TC and RC, LS-DYNA's constraint codes (issue 14 item 2): TC holds the translations it
// codes, as *BOUNDARY_SPC_NODE would; RC 0 and 7 are accepted (pdamp's nodes do not rotate), RC 1-6
// refused with the card's file and line.
#include <array>
#include <catch2/catch.hpp>
#include <string>

#include "core/error.h"
#include "deck/deck_reader.h"
#include "support/temp_deck.h"

namespace {

// Three nodes on a spring chain; node 2's TC and RC (and node 1's, fully held, in LS-PrePost's
// fixed layout) as given.
std::string chain(const std::string& node2_codes) {
  return "*KEYWORD\n*NODE\n"
         "       1             0.0             0.0             0.0       7       7\n"
         "2, 1.0, 0.0, 0.0" +
         node2_codes +
         "\n3, 2.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 2, 1.0\n2, 3, 1.0\n*ELEMENT_SPRING\n1, 2, 3, 3, 100.0\n"
         "*CONTROL_TERMINATION\n1.0\n*END\n";
}

}  // namespace

TEST_CASE("*NODE TC holds the translations LS-DYNA's code names; RC 7 holds the rotations", "[reader][node]") {
  // LS-DYNA's codes, written as the axes each holds.
  const std::array<std::string, 8> held{"", "x", "y", "z", "xy", "yz", "xz", "xyz"};
  for (int tc = 0; tc <= 7; ++tc) {
    INFO("TC " << tc);
    pdamp::test::TempDir dir;
    const pdamp::Model m = pdamp::read_deck(dir.write("tc.k", chain(", " + std::to_string(tc) + ", 0")));
    // Node 1: fully held, rotations too; node 2 only when TC is not 0.
    REQUIRE(m.fixed_dofs.size() == (tc == 0 ? 1u : 2u));
    const pdamp::FixedDofs& one = m.fixed_dofs[0];
    CHECK(one.node == 1);
    for (bool f : one.fixed) CHECK(f);
    CHECK(m.is_structural(1));  // no mass, all translations held
    if (tc == 0) continue;
    const pdamp::FixedDofs& two = m.fixed_dofs[1];
    CHECK(two.node == 2);
    for (int d = 0; d < 3; ++d)
      CHECK(two.fixed[static_cast<size_t>(d)] == (held[static_cast<size_t>(tc)].find("xyz"[d]) != std::string::npos));
    for (int d = 3; d < 6; ++d) CHECK_FALSE(two.fixed[static_cast<size_t>(d)]);
    CHECK(two.where.line == 4);
  }
}

TEST_CASE("*NODE RC holding some rotations, or a code past 7, is refused with file, line and field", "[reader][node]") {
  for (const char* codes : {", 0, 1", ", 0, 6", ", 8, 0", ", 0, -1"}) {
    INFO("TC, RC" << codes);
    pdamp::test::TempDir dir;
    const std::string path = dir.write("rc.k", chain(codes));
    try {
      pdamp::read_deck(path);
      FAIL("no error");
    } catch (const pdamp::InputError& e) {
      CHECK(e.where().line == 4);
      CHECK(e.keyword() == "NODE");
      CHECK(e.field() == (std::string(codes) == ", 8, 0" ? "TC" : "RC"));
    }
  }
}
