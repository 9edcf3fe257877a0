// Elevated temperature: *CONTROL_TEMPERATURE, *MAT_ADD_TEMPERATURE_CURVES and *CONTACT_PARTICLE card 2.
// The values at T are the curves' interpolation to the last bit and replace the card values in the
// model; the summary shows both; a T outside a curve warns; every fault names file, line, keyword
// and field.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "contact/contact_laws.h"
#include "core/error.h"
#include "deck/deck_reader.h"
#include "model/model_summary.h"
#include "support/curve_arithmetic.h"
#include "support/temp_deck.h"

using Catch::Matchers::Contains;
using pdamp::test::between;
using pdamp::test::TempDir;

namespace {

// A host on a spring with a box of steel (MID 1) and polymer (MID 2) balls and a steel wall with a
// contact modulus (MID 3). `temperature` is the *CONTROL_TEMPERATURE block ("" for none), `add` the
// *MAT_ADD_TEMPERATURE_CURVES records, `contact` the *CONTACT_PARTICLE cards.
std::string deck(const std::string& temperature = "*CONTROL_TEMPERATURE\n87.5\n",
                 const std::string& add = "1, 10, 0, 0, 14\n2, 11, 12, 13, 14\n3, 10\n",
                 const std::string& contact = "0.3, , 1\n20, 0\n", const std::string& wall_e = "200.0e9") {
  return "*KEYWORD\n" + temperature +
         "*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, 0.5\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 4.9348e4, 1.571\n"
         "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n"
         "*MAT_ELASTIC\n1, 7800.0, 210.0e9, 0.30\n"
         "*MAT_VISCOELASTIC_MAXWELL3\n2, 1190.0, 3.0e9, 3.0e6, 1.0e-3, 0.35\n"
         "*MAT_RIGID\n3, 7850.0, " +
         wall_e +
         ", 0.30\n"
         "*MAT_ADD_TEMPERATURE_CURVES\n" +
         add +
         "*DEFINE_CURVE\n10\n20.0, 200.0e9\n300.0, 186.0e9\n"
         "*DEFINE_CURVE\n11\n20.0, 3.0e9\n100.0, 2.2e9\n200.0, 1.6e9\n"
         "*DEFINE_CURVE\n12\n20.0, 3.0e6\n200.0, 4.5e6\n"
         "*DEFINE_CURVE\n13, 0, 1.0, 1.0e-6\n20.0, 1.0e12\n80.0, 1.0e6\n100.0, 3.0e3\n160.0, 0.5\n"
         "*DEFINE_CURVE\n14\n20.0, 0.35\n100.0, 0.38\n160.0, 0.45\n"
         "*DEFINE_CURVE\n20\n20.0, 0.30\n160.0, 0.60\n"
         "*DEFINE_CURVE\n21\n20.0, 0.3\n100.0, -0.1\n160.0, -0.4\n"
         "*PART\nsteel balls\n1, 0, 1\npolymer balls\n2, 0, 2\nwall\n3, 0, 3\n"
         "*CAVITY_BOX\n1, 1, 3, -0.01, -0.01, -0.01, 0.01, 0.01, 0.01\n"
         "*PARTICLE_GENERATE\n1, 1, 3, 2.0e-3, 5\n2, 1, 3, 2.5e-3, 6\n"
         "*CONTACT_PARTICLE\n" +
         contact + "*CONTROL_TERMINATION\n0.1\n*END\n";
}

pdamp::Model read(const std::string& text, const TempDir& dir) { return pdamp::read_deck(dir.write("deck.k", text)); }

// The 1-based line of the first line of `text` that equals `line`.
int line_of(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l == line) return n;
  FAIL("no line '" << line << "' in the deck");
  return 0;
}

struct Expected {
  std::string line_text;  // the deck line the error must name
  std::string keyword, field, message_part;
};

void expect_error(const std::string& text, const Expected& x) {
  TempDir dir;
  const std::string path = dir.write("deck.k", text);
  try {
    pdamp::read_deck(path);
  } catch (const pdamp::InputError& e) {
    INFO("what(): " << e.what());
    CHECK(e.where().file == path);
    CHECK(e.where().line == line_of(text, x.line_text));
    CHECK(e.keyword() == x.keyword);
    CHECK(e.field() == x.field);
    CHECK_THAT(e.message(), Contains(x.message_part));
    CHECK_THAT(std::string(e.what()), Contains(path + ":" + std::to_string(line_of(text, x.line_text)) + ": *" +
                                               x.keyword + ": field " + x.field + ": "));
    return;
  }
  FAIL("the deck read without an error");
}

}  // namespace

TEST_CASE("temperature: the material values at T are the curves' interpolation, exactly", "[model][temperature]") {
  TempDir dir;
  const pdamp::Model m = read(deck(), dir);
  REQUIRE(m.temperature);
  CHECK(m.temperature->value == 87.5);

  const pdamp::Material& steel = *m.material(1);
  CHECK(steel.at_temperature);
  CHECK(steel.youngs_modulus == between(87.5, 20.0, 200.0e9, 300.0, 186.0e9));
  CHECK(steel.poisson_ratio == between(87.5, 20.0, 0.35, 100.0, 0.38));
  CHECK(steel.card.youngs_modulus == 210.0e9);
  CHECK(steel.card.poisson_ratio == 0.30);

  const pdamp::Material& polymer = *m.material(2);
  CHECK(polymer.at_temperature);
  CHECK(polymer.youngs_modulus == between(87.5, 20.0, 3.0e9, 100.0, 2.2e9));
  CHECK(polymer.long_term_modulus == between(87.5, 20.0, 3.0e6, 200.0, 4.5e6));
  CHECK(polymer.relaxation_time == between(87.5, 80.0, 1.0e6, 100.0, 3.0e3, 1.0e-6));  // SFO 1e-6: microseconds
  CHECK(polymer.poisson_ratio == between(87.5, 20.0, 0.35, 100.0, 0.38));
  CHECK(polymer.relaxation_time == m.curve(13)->value(87.5));
  CHECK(polymer.card.youngs_modulus == 3.0e9);
  CHECK(polymer.card.long_term_modulus == 3.0e6);
  CHECK(polymer.card.relaxation_time == 1.0e-3);
  CHECK(polymer.card.poisson_ratio == 0.35);
  CHECK(polymer.density == 1190.0);  // not temperature-dependent

  const pdamp::Material& wall = *m.material(3);
  CHECK(wall.youngs_modulus == between(87.5, 20.0, 200.0e9, 300.0, 186.0e9));
  CHECK(wall.poisson_ratio == 0.30);  // LCPR 0: the card's

  // FRIC from curve 20; FRICW left empty and LCFRICW 0: the wall friction follows FRIC at T.
  CHECK(m.contact.friction == between(87.5, 20.0, 0.30, 160.0, 0.60));
  CHECK(m.contact.wall_friction == m.contact.friction);
  CHECK(m.contact.card_friction == 0.3);
  CHECK(m.warnings.empty());
}

TEST_CASE("temperature: the ends of a curve hold outside it, with a warning naming the curve", "[model][temperature]") {
  TempDir dir;
  const pdamp::Model m = read(deck("*CONTROL_TEMPERATURE\n250.0\n"), dir);
  CHECK(m.material(2)->relaxation_time == 0.5e-6);  // curve 13 ends at 160
  CHECK(m.material(2)->poisson_ratio == 0.45);
  CHECK(m.material(2)->youngs_modulus == 1.6e9);
  CHECK(m.material(1)->youngs_modulus == between(250.0, 20.0, 200.0e9, 300.0, 186.0e9));  // inside: no warning
  std::string all;
  for (const std::string& w : m.warnings) all += w + "\n";
  INFO(all);
  CHECK_THAT(all, Contains("*MAT_ADD_TEMPERATURE_CURVES LCTAU (TAU of material 2): T = 250 is above the "
                           "temperatures of curve 13 (20 to 160): its end value 5e-07 holds"));
  CHECK_THAT(all, Contains("LCE (E0 of material 2): T = 250 is above the temperatures of curve 11 (20 to 200)"));
  CHECK_THAT(all, Contains("*CONTACT_PARTICLE LCFRIC (FRIC): T = 250 is above"));
  CHECK_THAT(all, !Contains("curve 10"));

  const pdamp::Model cold = read(deck("*CONTROL_TEMPERATURE\n-40.0\n"), dir);
  CHECK(cold.material(2)->relaxation_time == 1.0e6);  // 1e12 us
  CHECK(cold.contact.friction == 0.30);
  CHECK_FALSE(cold.warnings.empty());
  CHECK_THAT(cold.warnings.front(), Contains("T = -40 is below the temperatures of curve"));
}

TEST_CASE("temperature: FRICW, LCFRICW and fields left 0 keep what the card says", "[model][temperature]") {
  TempDir dir;
  // FRICW written: it stays; LCFRIC still moves FRIC.
  const pdamp::Model a = read(deck("*CONTROL_TEMPERATURE\n90.0\n", "2, 0, 0, 13\n", "0.3, 0.2, 1\n20\n"), dir);
  CHECK(a.contact.friction == between(90.0, 20.0, 0.30, 160.0, 0.60));
  CHECK(a.contact.wall_friction == 0.2);
  CHECK(a.material(2)->youngs_modulus == 3.0e9);  // LCE 0
  CHECK(a.material(2)->long_term_modulus == 3.0e6);
  CHECK(a.material(2)->relaxation_time == between(90.0, 80.0, 1.0e6, 100.0, 3.0e3, 1.0e-6));
  CHECK_FALSE(a.material(1)->at_temperature);  // no record for it
  CHECK(a.material(1)->youngs_modulus == 210.0e9);
  // LCFRICW alone.
  const pdamp::Model b = read(deck("*CONTROL_TEMPERATURE\n20.0\n", "2, 0, 0, 13\n", "0.3, , 1\n0, 20\n"), dir);
  CHECK(b.contact.friction == 0.3);
  CHECK(b.contact.wall_friction == 0.30);
  // No card 2, no curves: the card values, and a temperature that changes nothing is said so.
  const pdamp::Model c = read(deck("*CONTROL_TEMPERATURE\n90.0\n", "", "0.3, 0.2, 1\n"), dir);
  CHECK(c.contact.friction == 0.3);
  CHECK(c.contact.wall_friction == 0.2);
  REQUIRE(c.warnings.size() == 1);
  CHECK_THAT(c.warnings[0], Contains("nothing depends on it"));
}

TEST_CASE("temperature: the summary shows T, the values at T and the card values", "[model][temperature]") {
  TempDir dir;
  const pdamp::Model m = read(deck(), dir);
  std::ostringstream out;
  pdamp::write_model_summary(m, pdamp::select_contact_laws(m).summary, out);
  const std::string s = out.str();
  INFO(s);
  CHECK_THAT(s, Contains("Temperature: T = 87.5"));
  CHECK_THAT(s, Contains("E0 = 2.325e+09, EINF = 3.5625e+06, TAU = 0.626125, PR = "));
  CHECK_THAT(s, Contains("at T = 87.5 from *MAT_ADD_TEMPERATURE_CURVES (card: E0 = 3e+09 [curve 11], EINF = 3e+06 "
                         "[curve 12], TAU = 0.001 [curve 13], PR = 0.35 [curve 14])"));
  CHECK_THAT(s, Contains("friction particle-particle 0.444643, particle-wall 0.444643 (at T = 87.5; card: FRIC = 0.3 "
                         "[curve 20], FRICW = 0.3)"));
}

TEST_CASE("temperature: curves without *CONTROL_TEMPERATURE are an error at the curve's field",
          "[model][temperature][errors]") {
  expect_error(deck(""), {"1, 10, 0, 0, 14", "MAT_ADD_TEMPERATURE_CURVES", "LCE",
                          "temperature curves need the run temperature: the deck has no *CONTROL_TEMPERATURE"});
  expect_error(deck("", "2, 0, 0, 13\n"),
               {"2, 0, 0, 13", "MAT_ADD_TEMPERATURE_CURVES", "LCTAU", "*CONTROL_TEMPERATURE"});
  expect_error(deck("", "", "0.3, , 1\n0, 20\n"), {"0, 20", "CONTACT_PARTICLE", "LCFRICW", "*CONTROL_TEMPERATURE"});
}

TEST_CASE("temperature: each fault of the temperature cards names keyword and field", "[model][temperature][errors]") {
  const std::string mat = "MAT_ADD_TEMPERATURE_CURVES";
  SECTION("unknown material") {
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "7, 10\n"), {"7, 10", mat, "MID", "material 7 is not defined"});
  }
  SECTION("a second record for one material") {
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "2, 11\n2, 0, 12\n"),
                 {"2, 0, 12", mat, "MID", "material 2 already has temperature curves at "});
  }
  SECTION("unknown curve ids") {
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "2, 11, 99\n"),
                 {"2, 11, 99", mat, "LCEINF", "curve 99 is not defined by *DEFINE_CURVE or *DEFINE_CURVE_FUNCTION"});
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "", "0.3, , 1\n98\n"),
                 {"98", "CONTACT_PARTICLE", "LCFRIC", "curve 98 is not defined"});
  }
  SECTION("a curve for a property the material does not have") {
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "1, 0, 0, 13\n"),
                 {"1, 0, 0, 13", mat, "LCTAU", "material 1 is *MAT_ELASTIC, which has no TAU"});
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "3, 0, 12\n"),
                 {"3, 0, 12", mat, "LCEINF", "material 3 is *MAT_RIGID, which has no EINF"});
    expect_error(deck("*CONTROL_TEMPERATURE\n50.0\n", "3, 10\n", "0.3, , 1\n", "0.0"),
                 {"3, 10", mat, "LCE", "is *MAT_RIGID with E = 0 (a rigid contact)"});
  }
  SECTION("non-positive modulus or relaxation time at T") {
    // Curve 21 is -0.1 at T = 100.
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "1, 21\n"),
                 {"1, 21", mat, "LCE", "at T = 100, curve 21 gives E = -0.1: the modulus must be > 0"});
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "2, 0, 21\n"), {"2, 0, 21", mat, "LCEINF", "must be > 0"});
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "2, 0, 0, 21\n"),
                 {"2, 0, 0, 21", mat, "LCTAU", "gives TAU = -0.1: the relaxation time must be > 0"});
  }
  SECTION("PR outside [0, 0.5) at T") {
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "2, 0, 0, 0, 21\n"),
                 {"2, 0, 0, 0, 21", mat, "LCPR", "gives PR = -0.1: Poisson's ratio must be in [0, 0.5)"});
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "2, 0, 0, 0, 11\n"),
                 {"2, 0, 0, 0, 11", mat, "LCPR", "Poisson's ratio must be in [0, 0.5)"});
  }
  SECTION("EINF above E0 at T") {
    // E0 from curve 12 (4.5e6 at 200), EINF from curve 11 (1.6e9 at 200).
    expect_error(deck("*CONTROL_TEMPERATURE\n200.0\n", "2, 12, 11\n"), {"2, 12, 11", mat, "LCEINF", "exceeds E0 = "});
  }
  SECTION("negative friction at T") {
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "", "0.3, , 1\n0, 21\n"),
                 {"0, 21", "CONTACT_PARTICLE", "LCFRICW",
                  "at T = 100, curve 21 gives FRICW = -0.1: a friction coefficient must be >= 0"});
    expect_error(deck("*CONTROL_TEMPERATURE\n100.0\n", "", "0.3, , 1\n21, 0\n"),
                 {"21, 0", "CONTACT_PARTICLE", "LCFRIC", "gives FRIC = -0.1"});
  }
  SECTION("*CONTROL_TEMPERATURE needs T") {
    expect_error(deck("*CONTROL_TEMPERATURE\n,\n"), {",", "CONTROL_TEMPERATURE", "T", ""});
  }
}
