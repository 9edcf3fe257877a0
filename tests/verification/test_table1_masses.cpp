// verification.md item 13: the paper's Table 1. Each configuration of input_decks/table1/table1.k
// (selected with -D CONFIG=k) carries the paper's total particle mass within 0.5 %; the
// equivalent-mass row carries its lumped mass instead of particles.
#include <array>
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "deck/deck_reader.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

using pdamp::test::BinaryResult;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

const char* kDeck = PDAMP_SOURCE_DIR "/input_decks/table1/table1.k";

struct Row {
  int config;
  int spheres;
  double diameter_cm;
  double paper_mass_g;
};
// Table 1 of the paper, row by row.
const std::array<Row, 8> kTable1 = {{{0, 0, 0.0, 1.2253},
                                     {1, 1, 0.635, 1.0539},
                                     {2, 2, 0.555625, 1.4121},
                                     {3, 3, 0.47625, 1.3339},
                                     {4, 5, 0.396875, 1.2865},
                                     {5, 10, 0.3175, 1.3174},
                                     {6, 24, 0.238125, 1.3338},
                                     {7, 80, 0.15875, 1.3174}}};
constexpr double kTipMass = 16.107;  // the beam's modal mass in beam_and_cavity.k

pdamp::Model read_config(int config) {
  pdamp::DeckOptions options;
  options.overrides = {{"CONFIG", std::to_string(config)}};
  return pdamp::read_deck(kDeck, options);
}

}  // namespace

TEST_CASE("Table 1: every configuration's mass within 0.5 % of the paper", "[table1][verification]") {
  for (const Row& row : kTable1) {
    INFO("CONFIG " << row.config);
    const pdamp::Model m = read_config(row.config);
    REQUIRE(m.particle_count(1) == row.spheres);
    if (row.spheres == 0) {
      const double added = m.node_mass(1) - kTipMass;
      CHECK(std::abs(added - row.paper_mass_g) / row.paper_mass_g < 0.005);
      CHECK(m.particle_mass(1) == 0.0);
    } else {
      REQUIRE(m.generations.size() == 1);
      CHECK(2 * m.generations[0].radius == Approx(row.diameter_cm).epsilon(1e-12));
      CHECK(std::abs(m.particle_mass(1) - row.paper_mass_g) / row.paper_mass_g < 0.005);
      CHECK(m.node_mass(1) == Approx(kTipMass).epsilon(1e-12));  // no added mass on particle rows
    }
  }
}

TEST_CASE("Table 1: pdamp check reports the mass the paper gives", "[table1][verification][cli]") {
  // The 80-sphere row through the command line, as an analyst would read it.
  const TempDir dir;
  const BinaryResult r = run_pdamp(std::string("check ") + kDeck + " -D CONFIG=7", dir.path());
  REQUIRE(r.status != -1);  // the command ran
  const std::string output = r.out + r.err;
  std::smatch match;
  REQUIRE(std::regex_search(output, match, std::regex(R"(part 1: 80 spheres, .*total mass ([0-9.eE+-]+) g)")));
  const double reported = std::stod(match[1]);
  CHECK(std::abs(reported - 1.3174) / 1.3174 < 0.005);
}
