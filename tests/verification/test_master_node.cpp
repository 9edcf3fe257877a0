// verification.md item 7: the master node alone (a lumped mass on a spring and dashpot to ground).
// - Free decay from x0: x(t) = x0 e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t),
//   wd = wn sqrt(1 - zeta^2): the run follows it, and its damped frequency (from zero crossings) and
//   decay rate (from successive peaks) match the closed form.
// - Forced by F0 sin(w t): the steady state X sin(w t - phi), X = F0 / sqrt((k - m w^2)^2 + (c w)^2),
//   phi = atan2(c w, k - m w^2) (the analytic receptance), at five frequencies around resonance.
//   The run starts on the steady state (x(0) = -X sin phi, v(0) = X w cos phi), so no transient hides it.
// - The integrator's error falls at its theoretical order (2, velocity Verlet; the dashpot sees a
//   predicted velocity so damping keeps the order).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/deck_number.h"
#include "support/run_deck.h"
#include "support/sine_fit.h"

using pdamp::test::DeckRun;
using pdamp::test::fit_node_sine;
using pdamp::test::num;
using pdamp::test::SineFit;

namespace {

constexpr double kMass = 2.0, kStiffness = 8.0e4;  // wn = 200 rad/s, 31.8 Hz
const double kWn = std::sqrt(kStiffness / kMass);

std::string oscillator(double zeta, double dt, double t_end, const std::string& extra) {
  const double c = 2.0 * zeta * std::sqrt(kStiffness * kMass);
  return "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, " + num(kMass) + "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " +
         num(kStiffness) + ", " + num(c) + "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n*CONTROL_TERMINATION\n" +
         num(t_end) + ",\n*CONTROL_TIMESTEP\n" + num(dt) + ",\n" + extra + "*END\n";
}

double free_decay(double zeta, double x0, double t) {
  const double wd = kWn * std::sqrt(1 - zeta * zeta);
  return x0 * std::exp(-zeta * kWn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

// Largest error of the free decay over [0, t_end] at step dt, relative to x0.
double decay_error(double zeta, double dt, double t_end) {
  DeckRun run(oscillator(zeta, dt, t_end, "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.001\n"));
  double worst = 0.0;
  while (!run->finished()) {
    run->step();
    worst = std::max(worst, std::abs(run->structure().nodes[0].u.z() - free_decay(zeta, 0.001, run->time())));
  }
  return worst / 0.001;
}

}  // namespace

TEST_CASE("master node: free decay follows the closed form, frequency and decay rate", "[verification][structure]") {
  const double zeta = 0.02, dt = 2.0 * M_PI / kWn / 400.0, t_end = 0.5;
  DeckRun run(oscillator(zeta, dt, t_end, "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.001\n"));
  std::vector<double> crossings, peaks, peak_times;
  double prev = 0.001, prev2 = 0.001, t_prev = 0.0, worst = 0.0;
  while (!run->finished()) {
    run->step();
    const double x = run->structure().nodes[0].u.z(), t = run->time();
    worst = std::max(worst, std::abs(x - free_decay(zeta, 0.001, t)));
    if (prev > 0 && x <= 0) crossings.push_back(t_prev + (t - t_prev) * prev / (prev - x));
    if (prev > prev2 && prev >= x && prev > 0) {  // a positive peak at the previous step
      peaks.push_back(prev);
      peak_times.push_back(t_prev);
    }
    prev2 = prev;
    prev = x;
    t_prev = t;
  }
  const double wd = kWn * std::sqrt(1 - zeta * zeta);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double decrement = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  std::printf("free decay: max error %.3g of x0; damped period %.8g (exact %.8g); log decrement %.6g (exact %.6g)\n",
              worst / 0.001, period, 2 * M_PI / wd, decrement, 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta));
  CHECK(worst / 0.001 < 1e-3);
  CHECK(period == Approx(2 * M_PI / wd).epsilon(1e-4));
  CHECK(decrement == Approx(2 * M_PI * zeta / std::sqrt(1 - zeta * zeta)).epsilon(1e-3));
}

TEST_CASE("master node: forced response matches the analytic receptance at five frequencies",
          "[verification][structure]") {
  const double zeta = 0.05, f0 = 10.0;
  const double c = 2.0 * zeta * std::sqrt(kStiffness * kMass);
  for (double ratio : {0.5, 0.9, 1.0, 1.1, 2.0}) {
    const double w = ratio * kWn, hz = w / (2 * M_PI);
    const double amplitude = f0 / std::hypot(kStiffness - kMass * w * w, c * w);
    const double phase = std::atan2(c * w, kStiffness - kMass * w * w);
    const double period = 2 * M_PI / w, dt = period / 500.0;
    const std::string extra = "*LOAD_NODE_SINE\n1, 3, " + num(f0) + ", " + num(hz) +
                              "\n*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, " + num(-amplitude * std::sin(phase)) +
                              "\n*INITIAL_VELOCITY_NODE\n1, 0.0, 0.0, " + num(amplitude * w * std::cos(phase)) + "\n";
    DeckRun run(oscillator(zeta, dt, 5 * period, extra));
    // Least-squares fit x = a sin(w t) + b cos(w t) over whole periods.
    const SineFit fit = fit_node_sine(run, w);
    const double fitted_amplitude = fit.amplitude, fitted_phase = fit.phase;
    std::printf("forced at %.2f wn: amplitude %.8g (exact %.8g), phase %.6f rad (exact %.6f)\n", ratio,
                fitted_amplitude, amplitude, fitted_phase, phase);
    INFO("w / wn = " << ratio);
    CHECK(fitted_amplitude == Approx(amplitude).epsilon(1e-3));
    CHECK(fitted_phase == Approx(phase).margin(1e-3));
  }
}

TEST_CASE("master node: the integrator converges at second order, with and without damping",
          "[verification][structure]") {
  for (double zeta : {0.0, 0.05}) {
    const double base = 2.0 * M_PI / kWn / 50.0;
    const double e1 = decay_error(zeta, base, 0.3), e2 = decay_error(zeta, base / 2, 0.3),
                 e4 = decay_error(zeta, base / 4, 0.3);
    const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e4);
    std::printf("convergence, zeta %.2f: errors %.3g %.3g %.3g, observed order %.3f %.3f\n", zeta, e1, e2, e4, order1,
                order2);
    INFO("zeta " << zeta);
    CHECK(order1 == Approx(2.0).margin(0.1));
    CHECK(order2 == Approx(2.0).margin(0.1));
  }
}
