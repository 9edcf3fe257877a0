// verification.md item 8: added mass. A damper whose particle cannot move relative to its cavity
// behaves like the structure with that mass added.
//
// One steel sphere (radius r = 10 mm, m = rho 4/3 pi r^3 = 32.9 g) is held with a small preload in a
// cubic box it just fits: each wall sits 5e-4 r inside the sphere (validation accepts up to 1e-3 r),
// so every wall presses on it with the Hertz force 4/3 E* sqrt(r) d0^(3/2) = 314 N. The box rides on
// a master node (M = 1 kg) on a spring k = 4e4 N/m to ground along z. The linearised contact stiffness
// of the two z walls, 2 (3/2) (4/3) E* sqrt(r d0) = 1.9e8 N/m, puts the rattle mode near 12 kHz, 380
// times above the structure, and the preload is 250 times the largest inertial force the sphere
// needs (m w^2 u = 1.3 N at u = 1 mm), so the contacts never open and the sphere moves with the box:
//   free vibration   f = sqrt(k / (M + m)) / 2 pi      (the two-mass correction is ~(w/w_c)^2 m/M ~ 1e-7),
//   forced, F0 sin(w t), dashpot c: X = F0 / sqrt((k - (M + m) w^2)^2 + (c w)^2),
//                                  phi = atan2(c w, k - (M + m) w^2).
// m / M = 3.3 % moves the frequency by 1.6 % and the receptance at 0.8 wn by 5.7 %, so the bare
// structure's values fail both tolerances (checked below).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/sphere.h"
#include "support/deck_number.h"
#include "support/run_deck.h"
#include "support/sine_fit.h"

using pdamp::test::DeckRun;
using pdamp::test::fit_node_sine;
using pdamp::test::num;
using pdamp::test::SineFit;

namespace {

constexpr double kM = 1.0, kK = 4.0e4, kR = 0.01, kRho = 7860.0, kPreload = 5.0e-4;  // preload overlap / r
const double kParticleMass = pdamp::sphere_mass(kRho, kR);

// The master node (z free, on the spring and dashpot c), the box and the sphere at its centre.
std::string damper(double c, double t_end, const std::string& extra) {
  const double h = kR * (1.0 - kPreload);  // half-width of the box
  const std::string box = num(-h) + ", " + num(-h) + ", " + num(-h) + ", " + num(h) + ", " + num(h) + ", " + num(h);
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n2, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(kM) +
         "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " + num(kK) + ", " + num(c) +
         "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n"
         "*MAT_ELASTIC\n1, " +
         num(kRho) +
         ", 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n"
         "*PART\nball\n1, 0, 1\n*PART\nbox\n2, 0, 2\n*CAVITY_BOX\n1, 1, 2, " +
         box + "\n*PARTICLE_SPHERE\n2, 1, " + num(kR) + "\n*CONTROL_TERMINATION\n" + num(t_end) + ",\n" + extra +
         "*END\n";
}

}  // namespace

TEST_CASE("added mass: a preloaded sphere in its box adds its mass to the free vibration frequency",
          "[verification][structure]") {
  const double w_added = std::sqrt(kK / (kM + kParticleMass)), w_bare = std::sqrt(kK / kM);
  const double f_added = w_added / (2 * M_PI), f_bare = w_bare / (2 * M_PI);
  const double t_end = 6.5 / f_added;
  DeckRun run(damper(0.0, t_end, "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.001\n"));
  std::vector<double> crossings;
  double prev = run->structure().nodes[0].u.z(), t_prev = 0.0, worst_gap = 0.0;
  const double preload_force = 4.0 / 3.0 * 1.93e11 / (1 - 0.29 * 0.29) * std::sqrt(kR) * std::pow(kPreload * kR, 1.5);
  size_t min_contacts = 6;
  double max_net_force = 0.0;
  while (!run->finished()) {
    run->step();
    const double x = run->structure().nodes[0].u.z(), t = run->time();
    if (prev > 0 && x <= 0) crossings.push_back(t_prev + (t - t_prev) * prev / (prev - x));
    // The sphere stays with the box: its displacement relative to the node.
    worst_gap = std::max(worst_gap, std::abs(run.x(2).z() - x));
    // All six walls keep pressing (no contact opens); the sphere's net force m a is far below the preload.
    min_contacts = std::min(min_contacts, run->active_contacts());
    max_net_force = std::max(max_net_force, run.force(2).norm());
    prev = x;
    t_prev = t;
  }
  REQUIRE(crossings.size() >= 6);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double f = 1.0 / period;
  std::printf(
      "added mass: m/M = %.4f, dt %.3g; frequency %.8g Hz, with added mass %.8g (error %.2e), bare %.8g "
      "(off by %.2e); largest sphere-box motion %.3g m; contacts %zu of 6 throughout; net force on the sphere <= %.3g "
      "N, "
      "preload %.4g N\n",
      kParticleMass / kM, run->dt(), f, f_added, f / f_added - 1, f_bare, f / f_bare - 1, worst_gap, min_contacts,
      max_net_force, preload_force);
  CHECK(f == Approx(f_added).epsilon(1e-3));
  CHECK(std::abs(f / f_bare - 1) > 5e-3);  // the bare structure's frequency would fail the 0.1 % check
  CHECK(worst_gap < 1e-3 * kR);            // the sphere moved with its box
  CHECK(min_contacts == 6);                // no contact opened
  CHECK(max_net_force < 0.05 * preload_force);
}

TEST_CASE("added mass: the forced amplitude matches the receptance of the structure with the added mass",
          "[verification][structure]") {
  const double zeta = 0.05, f0 = 15.0;
  const double m_total = kM + kParticleMass;
  const double c = 2.0 * zeta * std::sqrt(kK * m_total);
  const double w = 0.8 * std::sqrt(kK / m_total), hz = w / (2 * M_PI), period = 1.0 / hz;
  const double amplitude = f0 / std::hypot(kK - m_total * w * w, c * w);
  const double phase = std::atan2(c * w, kK - m_total * w * w);
  const double bare = f0 / std::hypot(kK - kM * w * w, c * w);
  // Start on the steady state, node and sphere together: x(0) = -X sin phi, v(0) = X w cos phi.
  const std::string extra = "*LOAD_NODE_SINE\n1, 3, " + num(f0) + ", " + num(hz) +
                            "\n*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, " + num(-amplitude * std::sin(phase)) +
                            "\n*INITIAL_VELOCITY_NODE\n1, 0.0, 0.0, " + num(amplitude * w * std::cos(phase)) +
                            "\n2, 0.0, 0.0, " + num(amplitude * w * std::cos(phase)) + "\n";
  DeckRun run(damper(c, 5 * period, extra));
  // Least-squares fit x = a sin(w t) + b cos(w t) over whole periods.
  const SineFit fit = fit_node_sine(run, w);
  const double fitted_amplitude = fit.amplitude, fitted_phase = fit.phase;
  std::printf(
      "added mass, forced at 0.8 wn: amplitude %.8g (added-mass receptance %.8g, error %.2e; bare %.8g, off by "
      "%.2e), phase %.6f rad (exact %.6f)\n",
      fitted_amplitude, amplitude, fitted_amplitude / amplitude - 1, bare, fitted_amplitude / bare - 1, fitted_phase,
      phase);
  CHECK(fitted_amplitude == Approx(amplitude).epsilon(1e-3));
  CHECK(fitted_phase == Approx(phase).margin(1e-3));
  CHECK(std::abs(fitted_amplitude / bare - 1) > 1e-2);  // the bare structure's receptance would fail
}
