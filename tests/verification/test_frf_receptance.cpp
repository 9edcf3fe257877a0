// verification.md item 12: `pdamp frf` of a stepped sweep of the bare structure matches the analytic
// receptance. The mass-spring-dashpot m = 2, k = 8e4 (fn = 31.83 Hz), zeta = 0.05, forced by
// *LOAD_NODE_SWEEP MODE 1 with F = 10 at 20, 24, ..., 44 Hz (0.8 s per dwell), up and, in a second
// run, down. Its steady state at w is X sin(w t + phase) under F sin(w t) with
//   X / F = 1 / sqrt((k - m w^2)^2 + (c w)^2),  phase = -atan2(c w, k - m w^2)
// (the response lags: 0 below resonance, -90 at it, towards -180 above). Each dwell starts with the
// previous dwell's motion, a transient decaying at zeta wn = 10 /s that `pdamp frf` must wait out.
// Asserted at every frequency of both sweeps: amplitude within 1 %, phase within 0.5 degrees, and the
// complex receptance within 1 %; the peak at the dwell nearest resonance; every dwell settled.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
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

constexpr double kMass = 2.0, kStiffness = 8.0e4, kZeta = 0.05, kForce = 10.0;
const double kDamping = 2.0 * kZeta * std::sqrt(kStiffness * kMass);

std::complex<double> receptance(double hz) {
  const double w = 2 * M_PI * hz;
  return 1.0 / std::complex<double>(kStiffness - kMass * w * w, kDamping * w);  // phase -atan2(c w, k - m w^2)
}

std::string sweep_deck(double f1, double f2) {
  const double dt = 2.0 * M_PI / std::sqrt(kStiffness / kMass) / 400.0;
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(kMass) +
         "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " + num(kStiffness) + ", " + num(kDamping) +
         "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n" + "*LOAD_NODE_SWEEP\n1, 3, " + num(kForce) + ", " + num(f1) +
         ", " + num(f2) + ", 1, 0.8, 7\n" + "*CONTROL_TERMINATION\n5.6,\n*CONTROL_TIMESTEP\n" + num(dt) +
         ",\n*DATABASE_HISTORY_NODE\n1\n" + "*DATABASE_NODOUT\n" + num(2 * dt) + ",\n*END\n";
}

}  // namespace

TEST_CASE("frf of a stepped sweep matches the analytic receptance, up and down", "[verification][post][frf]") {
  TempDir dir;
  const std::string up = (dir.path() / "up").string(), down = (dir.path() / "down").string();
  for (const auto& [name, f1, f2] : {std::tuple{up, 20.0, 44.0}, std::tuple{down, 44.0, 20.0}}) {
    const std::string deck = dir.write(std::filesystem::path(name).filename().string() + ".k", sweep_deck(f1, f2));
    const auto run = run_pdamp("run '" + deck + "' -o '" + name + "'", dir.path());
    INFO(run.err);
    REQUIRE(run.status == 0);
    REQUIRE(std::filesystem::exists(name + "/sweep.csv"));
  }
  // A "measured" FRF to overlay: the analytic amplitude on a finer grid.
  std::string measured = "freq,amplitude\n";
  for (double f = 18.0; f <= 46.0; f += 0.5) measured += num(f) + "," + num(kForce * std::abs(receptance(f))) + "\n";
  const std::string measured_csv = dir.write("measured.csv", measured);

  const auto frf = run_pdamp("frf '" + up + "' '" + down + "' --measured '" + measured_csv + "'", dir.path());
  INFO(frf.out << frf.err);
  REQUIRE(frf.status == 0);
  CHECK(std::filesystem::file_size(up + "/frf.png") > 1000);
  const auto k = key_values(frf.out);

  for (const std::string& name : {up, down}) {
    const pdamp::post::CsvTable t = pdamp::post::read_csv_table(name + "/frf.csv");
    REQUIRE(t.rows() == 7);
    double worst_amplitude = 0, worst_phase = 0, worst_receptance = 0, peak_amplitude = 0, peak_frequency = 0;
    for (std::size_t i = 0; i < t.rows(); ++i) {
      const double f = t.column("freq")[i];
      const std::complex<double> h = receptance(f);
      const double amplitude = t.column("amplitude")[i], phase = t.column("phase")[i];
      INFO(name << " at " << f << " Hz: amplitude " << amplitude << " (exact " << kForce * std::abs(h) << "), phase "
                << phase << " (exact " << std::arg(h) * 180 / M_PI << ")");
      CHECK(t.column("force_amplitude")[i] == kForce);
      CHECK(t.column("settled")[i] == 1.0);
      CHECK(t.column("receptance")[i] == Approx(amplitude / kForce).epsilon(1e-12));
      const double amplitude_error = std::abs(amplitude / (kForce * std::abs(h)) - 1);
      const double phase_error = std::abs(phase - std::arg(h) * 180 / M_PI);
      const double receptance_error =
          std::abs(t.column("receptance")[i] * std::polar(1.0, phase * M_PI / 180) - h) / std::abs(h);
      CHECK(amplitude_error < 0.01);
      CHECK(phase_error < 0.5);
      CHECK(receptance_error < 0.01);
      worst_amplitude = std::max(worst_amplitude, amplitude_error);
      worst_phase = std::max(worst_phase, phase_error);
      worst_receptance = std::max(worst_receptance, receptance_error);
      if (amplitude > peak_amplitude) {
        peak_amplitude = amplitude;
        peak_frequency = f;
      }
    }
    std::printf("frf %s: worst amplitude error %.2e, phase error %.3f deg, complex receptance error %.2e\n",
                std::filesystem::path(name).filename().c_str(), worst_amplitude, worst_phase, worst_receptance);
    CHECK(peak_frequency == 32.0);  // the dwell nearest fn = 31.83 Hz
    const std::string suffix = name == up ? "" : "_2";
    CHECK(std::stod(k.at("peak_frequency" + suffix)) == 32.0);
    CHECK(std::stod(k.at("peak_amplitude" + suffix)) == Approx(peak_amplitude).epsilon(1e-8));
  }
}
