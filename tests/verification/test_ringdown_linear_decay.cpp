// verification.md item 11: `pdamp ringdown` of a linear free decay returns the deck's damping ratio.
// A bare mass-spring-dashpot (m = 2, k = 8e4: wn = 200 rad/s, fn = 31.83 Hz; c = 2 zeta sqrt(k m)),
// released from rest at 1 mm (*INITIAL_DISPLACEMENT_NODE), run by the pdamp binary, then
// `pdamp ringdown`. Its free decay is x0 e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t):
// the Hilbert envelope falls by 20 log10(e) zeta wn dB per second, so
//   zeta = -slope / (20 log10(e) 2 pi fn), 20 log10(e) 2 pi = 54.575 (the paper's eq. 12 rounds it to 54.6)
// and the phase advances at wd = wn sqrt(1 - zeta^2). Asserted: zeta within 2e-4 of the deck's (tighter
// than the 1 % of item 11 so that the paper's rounded 54.6, 4.6e-4 off, would fail; a factor 2 or a
// natural log in place of log10 fails by far), the damped frequency within 1e-4 (the integrator's
// period error at T/800 is ~3e-6), every sliding window's zeta within 2 % (a linear decay has one
// damping at every amplitude), and the same zeta from the acceleration in dB re 1 g.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "post/csv_table.h"
#include "support/deck_number.h"
#include "support/key_values.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

using pdamp::test::key_values;
using pdamp::test::num;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

constexpr double kMass = 2.0, kStiffness = 8.0e4;

// The deck: one node moving along z only, 800 steps per period (the integrator's own damping error,
// O(dt^2), is then 5e-5 of zeta 0.002 and 6e-6 of 0.01; at 400 steps it is 1.3e-4 and 9e-5), history
// every 20 steps (40 samples per period).
std::string decay_deck(double zeta, double t_end) {
  const double c = 2.0 * zeta * std::sqrt(kStiffness * kMass);
  const double dt = 2.0 * M_PI / std::sqrt(kStiffness / kMass) / 800.0;
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(kMass) +
         "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " + num(kStiffness) + ", " + num(c) +
         "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n" +
         "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.001\n*CONTROL_TERMINATION\n" + num(t_end) +
         ",\n*CONTROL_TIMESTEP\n" + num(dt) + ",\n*DATABASE_HISTORY_NODE\n1\n*DATABASE_NODOUT\n" + num(10 * dt) +
         ",\n*END\n";
}

}  // namespace

TEST_CASE("ring-down of a linear free decay returns the deck's zeta and damped frequency",
          "[verification][post][ringdown]") {
  // zeta 0.01 over 2 s: 35 dB of decay; zeta 0.002 over 3 s: 10 dB.
  for (const auto& [zeta, t_end] : {std::pair{0.01, 2.0}, std::pair{0.002, 3.0}}) {
    TempDir dir;
    const std::string deck = dir.write("decay.k", decay_deck(zeta, t_end));
    const std::string out = (dir.path() / "out").string();
    const auto run = run_pdamp("run '" + deck + "' -o '" + out + "'", dir.path());
    INFO(run.err);
    REQUIRE(run.status == 0);
    // The plots for one case only: they cost an X server start.
    const auto ring = run_pdamp("ringdown '" + out + "'" + (zeta == 0.01 ? "" : " --plot no"), dir.path());
    INFO(ring.out << ring.err);
    REQUIRE(ring.status == 0);
    const auto k = key_values(ring.out);
    const double wn = std::sqrt(kStiffness / kMass), fd = wn * std::sqrt(1 - zeta * zeta) / (2 * M_PI);
    const double measured = std::stod(k.at("zeta")), frequency = std::stod(k.at("frequency"));
    const double with_54_6 = -std::stod(k.at("slope_db")) / (54.6 * std::stod(k.at("natural_frequency")));
    std::printf(
        "ringdown, deck zeta %.4g: zeta %.8g (error %.2e), with 54.6: error %.2e; fd %.8g Hz (exact %.8g, "
        "error %.2e)\n",
        zeta, measured, measured / zeta - 1, with_54_6 / zeta - 1, frequency, fd, frequency / fd - 1);
    INFO("deck zeta " << zeta);
    CHECK(k.at("signal") == "1.uz");  // the default: first history node, the DOF that moves
    CHECK(std::abs(measured / zeta - 1) < 2e-4);
    CHECK(std::abs(with_54_6 / zeta - 1) > 2e-4);  // the same tolerance rejects the rounded constant
    CHECK(std::abs(frequency / fd - 1) < 1e-4);

    const pdamp::post::CsvTable windows = pdamp::post::read_csv_table(out + "/damping_vs_amplitude.csv");
    REQUIRE(windows.rows() > 20);
    double worst = 0.0;
    for (double z : windows.column("zeta")) worst = std::max(worst, std::abs(z / zeta - 1));
    std::printf("ringdown, deck zeta %.4g: %zu windows, worst window zeta error %.2e\n", zeta, windows.rows(), worst);
    CHECK(worst < 0.02);
    if (zeta == 0.01) {
      CHECK(std::filesystem::file_size(out + "/ringdown.png") > 1000);
      CHECK(std::filesystem::file_size(out + "/damping_vs_amplitude.png") > 1000);
      // The acceleration, in dB re 1 g: the same decay. a(0) = -k x0 / m = -40 = -4.08 g.
      const auto accel = run_pdamp("ringdown '" + out + "' --signal a --g 9.81 --plot no", dir.path());
      REQUIRE(accel.status == 0);
      const auto a = key_values(accel.out);
      CHECK(a.at("signal") == "1.az");
      CHECK(std::abs(std::stod(a.at("zeta")) / zeta - 1) < 2e-4);
      const pdamp::post::CsvTable aw = pdamp::post::read_csv_table(out + "/damping_vs_amplitude.csv");
      const double centre = 0.5 * (aw.column("t_start")[0] + aw.column("t_end")[0]);
      const double expected_g = 40.0 / 9.81 * std::exp(-zeta * wn * centre);
      CHECK(aw.column("amplitude_db")[0] == Approx(20 * std::log10(expected_g)).margin(0.01));
    }
  }
}
