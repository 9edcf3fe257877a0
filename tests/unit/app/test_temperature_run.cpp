// `pdamp run` at elevated temperature: a deck whose material and friction values come from
// temperature curves at *CONTROL_TEMPERATURE T writes the same bytes of history.csv and energy.csv
// as the same deck with the values at T written on its cards.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "support/curve_arithmetic.h"
#include "support/deck_number.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

using pdamp::test::between;
using pdamp::test::num;
using pdamp::test::read_file;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

constexpr double kT = 112.5;

// A ring-down of a host on a spring carrying a box of polymer (Maxwell3) and steel balls, with
// Mindlin friction (TMODEL 3, so PR and E enter the tangential stiffness too). `materials` and
// `contact` are the parts that differ between the two decks.
std::string ring_down(const std::string& materials, const std::string& contact) {
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, 0.02\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 7.9e2, 0.0\n"
         "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n" +
         materials +
         "*PART\npolymer balls\n1, 0, 1\nsteel balls\n2, 0, 2\nwall\n3, 0, 3\n"
         "*CAVITY_BOX\n1, 1, 3, -0.006, -0.006, -0.006, 0.006, 0.006, 0.006\n"
         "*PARTICLE_GENERATE\n1, 1, 4, 1.5e-3, 3\n2, 1, 2, 1.5e-3, 4\n" +
         contact +
         "*LOAD_BODY_GRAVITY\n0.0, 0.0, -9.81\n*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.004\n"
         "*CONTROL_TERMINATION\n0.03\n*DATABASE_HISTORY_NODE\n1\n*DATABASE_NODOUT\n2.0e-4\n*DATABASE_GLSTAT\n2.0e-4\n"
         "*END\n";
}

}  // namespace

TEST_CASE("run: temperature curves at T give the bytes of the deck with the values at T on its cards",
          "[app][run][temperature]") {
  const std::string with_curves =
      ring_down("*CONTROL_TEMPERATURE\n" + num(kT) +
                    "\n"
                    "*MAT_VISCOELASTIC_MAXWELL3\n1, 1190.0, 3.0e9, 3.0e6, 1.0, 0.35\n"
                    "*MAT_ELASTIC\n2, 7800.0, 210.0e9, 0.30\n*MAT_RIGID\n3, 7850.0, 200.0e9, 0.30\n"
                    "*MAT_ADD_TEMPERATURE_CURVES\n1, 11, 12, 13, 14\n3, 10\n"
                    "*DEFINE_CURVE\n10\n20.0, 200.0e9\n300.0, 186.0e9\n"
                    "*DEFINE_CURVE\n11\n20.0, 3.0e9\n100.0, 2.2e9\n200.0, 1.6e9\n"
                    "*DEFINE_CURVE\n12\n20.0, 3.0e6\n200.0, 4.5e6\n"
                    "*DEFINE_CURVE\n13, 0, 1.0, 1.0e-6\n100.0, 3.0e3\n120.0, 1.0e2\n140.0, 2.0e1\n"
                    "*DEFINE_CURVE\n14\n20.0, 0.35\n160.0, 0.45\n"
                    "*DEFINE_CURVE\n20\n20.0, 0.30\n160.0, 0.60\n*DEFINE_CURVE\n21\n20.0, 0.20\n160.0, 0.40\n",
                "*CONTACT_PARTICLE\n0.3, 0.2, 3\n20, 21\n");
  const std::string on_cards = ring_down(
      "*MAT_VISCOELASTIC_MAXWELL3\n1, 1190.0, " + num(between(kT, 100.0, 2.2e9, 200.0, 1.6e9)) + ", " +
          num(between(kT, 20.0, 3.0e6, 200.0, 4.5e6)) + ", " + num(between(kT, 100.0, 3.0e3, 120.0, 1.0e2, 1.0e-6)) +
          ", " + num(between(kT, 20.0, 0.35, 160.0, 0.45)) + "\n*MAT_ELASTIC\n2, 7800.0, 210.0e9, 0.30\n" +
          "*MAT_RIGID\n3, 7850.0, " + num(between(kT, 20.0, 200.0e9, 300.0, 186.0e9)) + ", 0.30\n",
      "*CONTACT_PARTICLE\n" + num(between(kT, 20.0, 0.30, 160.0, 0.60)) + ", " +
          num(between(kT, 20.0, 0.20, 160.0, 0.40)) + ", 3\n");
  // And the card values unchanged: a different run, so that the comparison can fail.
  const std::string at_card_values = ring_down(
      "*MAT_VISCOELASTIC_MAXWELL3\n1, 1190.0, 3.0e9, 3.0e6, 1.0, 0.35\n*MAT_ELASTIC\n2, 7800.0, 210.0e9, 0.30\n"
      "*MAT_RIGID\n3, 7850.0, 200.0e9, 0.30\n",
      "*CONTACT_PARTICLE\n0.3, 0.2, 3\n");

  TempDir dir;
  const std::string a = dir.write("curves.k", with_curves), b = dir.write("cards.k", on_cards),
                    c = dir.write("room.k", at_card_values);
  for (const auto& [deck, out] : {std::pair{a, "a"}, std::pair{b, "b"}, std::pair{c, "c"}}) {
    const auto r = run_pdamp("run " + deck + " -o " + (dir.path() / out).string(), dir.path());
    INFO(deck << ": " << r.err);
    REQUIRE(r.status == 0);
  }
  for (const char* file : {"history.csv", "energy.csv"}) {
    INFO(file);
    const std::string ha = read_file(dir.path() / "a" / file), hb = read_file(dir.path() / "b" / file),
                      hc = read_file(dir.path() / "c" / file);
    CHECK(ha.size() > 1000);
    CHECK(ha == hb);
    CHECK(ha != hc);
  }
  // The log says which values were used.
  const std::string log = read_file(dir.path() / "a" / "pdamp.log");
  CHECK_THAT(log, Catch::Contains("Temperature: T = 112.5") &&
                      Catch::Contains("from *MAT_ADD_TEMPERATURE_CURVES (card: E0 = 3e+09 [curve 11]"));
}
