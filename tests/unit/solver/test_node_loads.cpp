// Unit tests of the node loads (solver/node_loads.h, model/loads.h) against closed forms:
// - stepped sweep: NSTEP equally spaced frequencies F1 + (F2 - F1) k / (NSTEP - 1), F1 and F2
//   included, each held for DWELL (up and down); the phase is the integral of 2 pi f(t), so it is
//   continuous at each frequency change: phase(t_k + eps) - phase(t_k - eps) = O(2 pi f eps);
// - linear sweep over T: f = F1 + (F2 - F1) t / T, phase = 2 pi (F1 t + (F2 - F1) t^2 / (2 T));
// - logarithmic sweep over T: f = F1 (F2/F1)^(t/T), phase = 2 pi F1 T / ln(F2/F1) ((F2/F1)^(t/T) - 1);
// - every sweep is inactive (no force) after it ends;
// - *LOAD_NODE_SINE: AMPL sin(2 pi FREQ (t - TSTART) + PHASE), zero outside [TSTART, TEND];
// - *LOAD_NODE_POINT with *DEFINE_CURVE and *DEFINE_CURVE_FUNCTION, scaled as LS-DYNA does:
//   value(t) = SFO (f(t / SFA - OFFA) + OFFO); applied to a free mass, its velocity at T is
//   (1/m) int_0^T F dt (velocity Verlet integrates the force with the trapezoidal rule).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/sphere.h"
#include "model/loads.h"
#include "solver/node_loads.h"
#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::SineLoad;
using pdamp::SweepLoad;
using pdamp::SweepMode;
using pdamp::test::DeckRun;
using pdamp::test::num;

namespace {

SweepLoad sweep(SweepMode mode, double f1, double f2, double dwell, int steps = 0) {
  SweepLoad s;
  s.node = 1;
  s.dof = 3;
  s.amplitude = 2.0;
  s.f1 = f1;
  s.f2 = f2;
  s.mode = mode;
  s.dwell = dwell;
  s.steps = steps;
  return s;
}

double phase_of(const SweepLoad& s, double t) {
  double f = 0.0;
  bool active = false;
  return pdamp::sweep_phase(s, t, f, active);
}
double frequency_of(const SweepLoad& s, double t) {
  double f = 0.0;
  bool active = false;
  pdamp::sweep_phase(s, t, f, active);
  return f;
}
bool active_at(const SweepLoad& s, double t) {
  double f = 0.0;
  bool active = false;
  pdamp::sweep_phase(s, t, f, active);
  return active;
}

// A free lumped mass (no spring, no constraint) with `loads`, stepped at dt to t_end.
std::string free_mass(double mass, double dt, double t_end, const std::string& loads) {
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(mass) + "\n*CONTROL_TERMINATION\n" +
         num(t_end) + ",\n*CONTROL_TIMESTEP\n" + num(dt) + ",\n" + loads + "*END\n";
}

void run_to_end(DeckRun& run) {
  while (!run->finished()) run->step();
}

}  // namespace

TEST_CASE("stepped sweep: the dwells' start phases, looked up, are the summed ones bit for bit", "[unit][loads]") {
  const SweepLoad s = sweep(SweepMode::Stepped, 25.0, 30.0, 1.0, 30);
  const std::vector<double> start = pdamp::stepped_dwell_start_phases(s);
  REQUIRE(start.size() == 30);
  for (double t = 0.0; t < 30.0; t += 0.37) {
    double f_sum = 0.0, f_table = 0.0;
    bool a_sum = false, a_table = false;
    const double summed = pdamp::sweep_phase(s, t, f_sum, a_sum);
    const double looked_up = pdamp::sweep_phase(s, t, f_table, a_table, &start);
    INFO("t = " << t);
    CHECK(looked_up == summed);  // exact: the table holds the loop's own partial sums
    CHECK(f_table == f_sum);
    CHECK(a_table == a_sum);
  }
  // A table of another sweep's size is not used.
  const std::vector<double> wrong(3, 1.0);
  double f = 0.0;
  bool active = false;
  CHECK(pdamp::sweep_phase(s, 12.5, f, active, &wrong) == phase_of(s, 12.5));
}

TEST_CASE("stepped sweep: NSTEP equal frequency steps F1..F2, up and down, phase continuous", "[unit][loads]") {
  for (const auto& [f1, f2] : {std::pair<double, double>{20.0, 200.0}, std::pair<double, double>{200.0, 20.0}}) {
    const int n = 7;
    const double dwell = 0.05;
    const SweepLoad s = sweep(SweepMode::Stepped, f1, f2, dwell, n);
    INFO("F1 " << f1 << " F2 " << f2);
    CHECK(s.duration() == Approx(n * dwell).epsilon(1e-15));
    double phase_sum = 0.0;  // 2 pi sum of f_m dwell over the finished steps
    for (int k = 0; k < n; ++k) {
      const double f_exact = f1 + (f2 - f1) * k / (n - 1);
      INFO("step " << k);
      // The frequency held over the step, at its start, middle and near its end.
      for (double w : {1e-9, 0.5, 1.0 - 1e-9}) {
        const double t = (k + w) * dwell;
        CHECK(frequency_of(s, t) == Approx(f_exact).epsilon(1e-14));
        CHECK(active_at(s, t));
        CHECK(phase_of(s, t) == Approx(phase_sum + 2 * M_PI * f_exact * (t - k * dwell)).epsilon(1e-12));
      }
      if (k > 0) {
        // Continuity at the change t_k = k dwell: the jump over [t_k - eps, t_k + eps] is only the
        // phase the two frequencies add in eps each (a discontinuous phase would jump by O(1)).
        const double tk = k * dwell, eps = 1e-9;
        const double f_before = f1 + (f2 - f1) * (k - 1) / (n - 1);
        const double jump = phase_of(s, tk + eps) - phase_of(s, tk - eps);
        CHECK(jump == Approx(2 * M_PI * (f_before + f_exact) * eps).epsilon(1e-3));
        CHECK(std::abs(std::sin(phase_of(s, tk + eps)) - std::sin(phase_of(s, tk - eps))) < 1e-5);
      }
      phase_sum += 2 * M_PI * f_exact * dwell;
    }
    CHECK(frequency_of(s, n * dwell - 1e-9) == Approx(f2).epsilon(1e-14));
    // After the last step: inactive, so no force.
    CHECK_FALSE(active_at(s, n * dwell + 1e-9));
    CHECK_FALSE(active_at(s, 10.0));
    CHECK_FALSE(active_at(s, -1e-9));
  }
  // One frequency only (F1 = F2, NSTEP 1).
  const SweepLoad one = sweep(SweepMode::Stepped, 50.0, 50.0, 0.1, 1);
  CHECK(frequency_of(one, 0.05) == Approx(50.0));
  CHECK(phase_of(one, 0.05) == Approx(2 * M_PI * 50.0 * 0.05).epsilon(1e-14));
  CHECK_FALSE(active_at(one, 0.1 + 1e-9));
}

TEST_CASE("linear sweep: phase 2 pi (F1 t + (F2 - F1) t^2 / (2 T)), frequency linear, off after T", "[unit][loads]") {
  for (const auto& [f1, f2] : {std::pair<double, double>{10.0, 100.0}, std::pair<double, double>{100.0, 10.0}}) {
    const double T = 0.3;
    const SweepLoad s = sweep(SweepMode::Linear, f1, f2, T);
    INFO("F1 " << f1 << " F2 " << f2);
    for (int i = 0; i <= 30; ++i) {
      const double t = T * i / 30.0 * (1 - 1e-12);
      CHECK(phase_of(s, t) == Approx(2 * M_PI * (f1 * t + (f2 - f1) * t * t / (2 * T))).epsilon(1e-13).margin(1e-13));
      CHECK(frequency_of(s, t) == Approx(f1 + (f2 - f1) * t / T).epsilon(1e-13));
      CHECK(active_at(s, t));
      // The frequency is the phase's rate: (phase(t + h) - phase(t - h)) / (2 h) / 2 pi.
      if (i > 0 && i < 30) {
        const double h = 1e-6;
        CHECK((phase_of(s, t + h) - phase_of(s, t - h)) / (2 * h) / (2 * M_PI) ==
              Approx(frequency_of(s, t)).epsilon(1e-7));
      }
    }
    CHECK_FALSE(active_at(s, T + 1e-9));
    CHECK_FALSE(active_at(s, 2 * T));
  }
}

TEST_CASE("logarithmic sweep: phase 2 pi F1 T / ln(F2/F1) ((F2/F1)^(t/T) - 1), off after T", "[unit][loads]") {
  for (const auto& [f1, f2] : {std::pair<double, double>{10.0, 100.0}, std::pair<double, double>{200.0, 20.0}}) {
    const double T = 0.5;
    const SweepLoad s = sweep(SweepMode::Logarithmic, f1, f2, T);
    INFO("F1 " << f1 << " F2 " << f2);
    const double r = f2 / f1;
    for (int i = 0; i <= 25; ++i) {
      const double t = T * i / 25.0 * (1 - 1e-12);
      CHECK(phase_of(s, t) ==
            Approx(2 * M_PI * f1 * T / std::log(r) * (std::pow(r, t / T) - 1)).epsilon(1e-12).margin(1e-13));
      CHECK(frequency_of(s, t) == Approx(f1 * std::pow(r, t / T)).epsilon(1e-12));
      if (i > 0 && i < 25) {
        const double h = 1e-6;
        CHECK((phase_of(s, t + h) - phase_of(s, t - h)) / (2 * h) / (2 * M_PI) ==
              Approx(frequency_of(s, t)).epsilon(1e-7));
      }
    }
    CHECK(frequency_of(s, T * (1 - 1e-12)) == Approx(f2).epsilon(1e-9));
    CHECK_FALSE(active_at(s, T + 1e-9));
  }
  // F1 = F2: a plain sine.
  const SweepLoad flat = sweep(SweepMode::Logarithmic, 30.0, 30.0, 0.2);
  CHECK(phase_of(flat, 0.1) == Approx(2 * M_PI * 30.0 * 0.1).epsilon(1e-14));
  CHECK(frequency_of(flat, 0.1) == Approx(30.0));
}

TEST_CASE("sine load: AMPL sin(2 pi FREQ (t - TSTART) + PHASE) inside [TSTART, TEND], zero outside", "[unit][loads]") {
  SineLoad l;
  l.node = 1;
  l.dof = 3;
  l.amplitude = 5.0;
  l.frequency = 60.0;
  l.phase_deg = 30.0;
  l.t_start = 0.1;
  l.t_end = 0.4;
  CHECK(pdamp::sine_force(l, 0.0) == 0.0);
  CHECK(pdamp::sine_force(l, 0.1 - 1e-9) == 0.0);
  CHECK(pdamp::sine_force(l, 0.4 + 1e-9) == 0.0);
  CHECK(pdamp::sine_force(l, 1.0) == 0.0);
  CHECK(pdamp::sine_force(l, 0.1) == Approx(5.0 * 0.5).epsilon(1e-14));  // sin(30 deg) at TSTART
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.1 + 0.3 * i / 40.0;
    CHECK(pdamp::sine_force(l, t) ==
          Approx(5.0 * std::sin(2 * M_PI * 60.0 * (t - 0.1) + M_PI / 6)).epsilon(1e-12).margin(1e-12));
  }
  // TEND 0: to the end of the run.
  l.t_end = 0.0;
  CHECK(pdamp::sine_force(l, 100.0 + 1.0 / 240.0) ==
        Approx(5.0 * std::sin(2 * M_PI * 60.0 * (100.0 + 1.0 / 240.0 - 0.1) + M_PI / 6)).epsilon(1e-9));
  CHECK(pdamp::sine_force(l, 0.05) == 0.0);
}

TEST_CASE("loads on a free mass: the velocity is the integral of F / m (sine window, sweep, then nothing)",
          "[unit][loads]") {
  // A sine from TSTART 0.013 to TEND 0.05 (30 deg), then a stepped sweep 40 -> 10 Hz (4 steps of 0.02)
  // on DOF 1, and on DOF 2 a linear sweep; after both the force is zero and the mass coasts.
  const double m = 0.5, dt = 1.0e-6, a1 = 3.0, a2 = 2.0;
  const std::string loads = "*LOAD_NODE_SINE\n1, 3, " + num(a1) +
                            ", 50.0, 30.0, 0.013, 0.05\n*LOAD_NODE_SWEEP\n1, 1, " + num(a2) +
                            ", 40.0, 10.0, 1, 0.02, 4\n1, 2, " + num(a2) + ", 20.0, 80.0, 2, 0.07\n";
  DeckRun run(free_mass(m, dt, 0.1, loads));
  double quiet = 0.0;  // the largest force after everything has ended (t > 0.08)
  while (!run->finished()) {
    run->step();
    if (run->time() > 0.08 + 10 * dt) quiet = std::max(quiet, run->structure().nodes[0].force.cwiseAbs().maxCoeff());
  }
  const pdamp::Vec3 v = run->structure().nodes[0].v;
  // DOF 3: int sin(w (t - t0) + p) = [cos p - cos(w (t1 - t0) + p)] / w.
  const double w = 2 * M_PI * 50.0, p = M_PI / 6;
  const double vz = a1 / m * (std::cos(p) - std::cos(w * 0.037 + p)) / w;
  // DOF 1: each step k at f_k from phase phi_k: int = [cos phi_k - cos(phi_k + 2 pi f_k dwell)] / (2 pi f_k).
  double vx = 0.0, phi = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double f = 40.0 - 30.0 * k / 3.0, wk = 2 * M_PI * f;
    vx += a2 / m * (std::cos(phi) - std::cos(phi + wk * 0.02)) / wk;
    phi += wk * 0.02;
  }
  // DOF 2: no closed form for the linear chirp's integral; a fine Simpson rule of sin(phase(t)).
  double vy = 0.0;
  {
    const int n = 200000;
    const double T = 0.07, h = T / n;
    auto g = [&](double t) { return std::sin(2 * M_PI * (20.0 * t + 60.0 * t * t / (2 * T))); };
    for (int i = 0; i <= n; ++i) vy += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * g(i * h);
    vy *= h / 3 * a2 / m;
  }
  std::printf("free mass under sine + sweeps: v = (%.10g, %.10g, %.10g), closed form (%.10g, %.10g, %.10g)\n", v.x(),
              v.y(), v.z(), vx, vy, vz);
  // The force jumps on and off at the window and sweep ends: the trapezoidal rule's error there
  // is at most a step's worth of the jump, AMPL dt / m.
  CHECK(std::abs(v.z() - vz) < a1 * dt / m);
  CHECK(std::abs(v.x() - vx) < a2 * dt / m);
  CHECK(std::abs(v.y() - vy) < a2 * dt / m);
  CHECK(quiet == 0.0);  // no force once the sweeps and the sine have ended
}

TEST_CASE("*LOAD_NODE_POINT with *DEFINE_CURVE: SFA, SFO, OFFA, OFFO as LS-DYNA; velocity = int F / m",
          "[unit][loads]") {
  // Points (a, o), scaled: value(t) = SFO (f(t / SFA - OFFA) + OFFO), SFA 2, SFO 3, OFFA 0.01, OFFO 0.5.
  // The point a_i lies at t_i = SFA (a_i + OFFA); before the first and after the last point f holds
  // its end values.
  const std::vector<std::pair<double, double>> pts{{0.0, 0.0}, {0.02, 1.0}, {0.04, 1.0}, {0.05, -2.0}, {0.06, 0.5}};
  const double sfa = 2.0, sfo = 3.0, offa = 0.01, offo = 0.5, sf = 1.5, m = 0.25, dt = 1.0e-5, t_end = 0.16;
  std::string curve = "*DEFINE_CURVE\n7, 0, " + num(sfa) + ", " + num(sfo) + ", " + num(offa) + ", " + num(offo) + "\n";
  for (const auto& [a, o] : pts) curve += num(a) + ", " + num(o) + "\n";
  // Curve 8: the same points with SFA = SFO = 0, which LS-DYNA reads as 1 (and no offsets): value = f(t).
  curve += "*DEFINE_CURVE\n8, 0, 0.0, 0.0\n";
  for (const auto& [a, o] : pts) curve += num(a) + ", " + num(o) + "\n";
  DeckRun run(free_mass(m, dt, t_end, curve + "*LOAD_NODE_POINT\n1, 3, 7, " + num(sf) + "\n"));
  const pdamp::Curve& unscaled = *run.model->curve(8);
  CHECK(unscaled.value(0.045) == Approx(-0.5).epsilon(1e-13));
  CHECK(unscaled.value(0.01) == Approx(0.5).epsilon(1e-13));
  CHECK(unscaled.value(-1.0) == 0.0);
  const pdamp::Curve& c = *run.model->curve(7);
  // Values by hand: t = 0.05 -> a = 0.015, f = 0.75, value = 3 (0.75 + 0.5) = 3.75;
  // t = 0.11 -> a = 0.045, f = -0.5, value = 0; before the first point f = 0 (value 1.5), after the last 0.5 (value 3).
  CHECK(c.value(0.05) == Approx(3.75).epsilon(1e-13));
  CHECK(c.value(0.11) == Approx(0.0).margin(1e-13));
  CHECK(c.value(0.0) == Approx(1.5).epsilon(1e-14));
  CHECK(c.value(0.5) == Approx(3.0).epsilon(1e-14));
  CHECK(c.value(0.09) == Approx(3.0 * (1.0 + 0.5)).epsilon(1e-13));  // a = 0.035, on the flat part
  // The exact integral of the piecewise-linear value over [0, t_end] (breakpoints at t_i).
  double integral = 0.0, t_prev = 0.0, v_prev = sfo * (pts.front().second + offo);
  for (const auto& [a, o] : pts) {
    const double t = sfa * (a + offa), value = sfo * (o + offo);
    integral += 0.5 * (v_prev + value) * (t - t_prev);
    t_prev = t, v_prev = value;
  }
  integral += v_prev * (t_end - t_prev);
  run_to_end(run);
  const double vz = run->structure().nodes[0].v.z(), exact = sf * integral / m;
  std::printf("curve load: v(T) = %.12g, int F/m = %.12g (relative %.3g)\n", vz, exact, std::abs(vz / exact - 1));
  // Breakpoints fall on steps (up to round-off in t): the trapezoidal rule is exact for a piecewise-linear force.
  CHECK(vz == Approx(exact).epsilon(1e-9));
  CHECK(run->structure().nodes[0].force.z() == Approx(sf * 3.0).epsilon(1e-12));  // past the last point
}

TEST_CASE("*LOAD_NODE_POINT with *DEFINE_CURVE_FUNCTION: scaled expression of TIME; velocity = int F / m",
          "[unit][loads]") {
  // g(TIME) = 5 sin(2 pi 50 TIME) + 2 TIME, with SFA 0.5, SFO 2, OFFA 0.01, OFFO 1:
  // value(t) = 2 (g(2 t - 0.01) + 1); int_0^T value = 2 T + [G(2T - 0.01) - G(-0.01)], G' = g,
  // G(a) = -5 cos(2 pi 50 a) / (2 pi 50) + a^2.
  const double m = 0.2, dt = 1.0e-6, T = 0.05, sf = 0.8;
  const std::string deck = free_mass(m, dt, T,
                                     "*DEFINE_CURVE_FUNCTION\n3, 0, 0.5, 2.0, 0.01, 1.0\n5*sin(2*pi*50*TIME) + 2*TIME\n"
                                     "*LOAD_NODE_POINT\n1, 2, 3, " +
                                         num(sf) + "\n");
  DeckRun run(deck);
  const pdamp::Curve& c = *run.model->curve(3);
  for (double t : {0.0, 0.013, 0.04}) {
    const double a = 2 * t - 0.01;
    CHECK(c.value(t) == Approx(2 * (5 * std::sin(2 * M_PI * 50 * a) + 2 * a + 1)).epsilon(1e-12));
  }
  run_to_end(run);
  auto G = [](double a) { return -5 * std::cos(2 * M_PI * 50 * a) / (2 * M_PI * 50) + a * a; };
  const double exact = sf / m * (2 * T + G(2 * T - 0.01) - G(-0.01));
  const double vy = run->structure().nodes[0].v.y();
  std::printf("function curve load: v(T) = %.12g, int F/m = %.12g (relative %.3g)\n", vy, exact,
              std::abs(vy / exact - 1));
  // Trapezoidal error: dt^2 / 12 |F'(T) - F'(0)| / m, F' ~ sf 2 5 (2 pi 50) 2: ~1e-9 here.
  CHECK(vy == Approx(exact).epsilon(1e-7));
}

TEST_CASE("a curve load on a particle node: the free sphere's velocity is int F / m", "[unit][loads]") {
  // A sphere in the middle of a large box (it never reaches a wall), no gravity, pushed by a ramp
  // F = SF t (curve (0,0)-(1,1)) along x: v(T) = SF T^2 / (2 m).
  const double r = 0.001, rho = 7860.0, sf = 2.0e-3, T = 0.02, dt = 1.0e-6;
  const double mass = pdamp::sphere_mass(rho, r);
  const std::string deck = pdamp::test::box_deck(
      "*NODE\n2, 0.0, 0.0, 0.0\n*PARTICLE_SPHERE\n2, 1, 0.001\n*DEFINE_CURVE\n5\n0.0, 0.0\n1.0, 1.0\n"
      "*LOAD_NODE_POINT\n2, 1, 5, " +
      num(sf) + "\n*CONTROL_TIMESTEP\n" + num(dt) + ",\n*CONTROL_TERMINATION\n" + num(T) + ",\n");
  DeckRun run(deck);
  while (!run->finished()) run->step();
  const double exact = sf * T * T / (2 * mass);
  std::printf("curve load on a particle: v(T) = %.12g, SF T^2 / 2m = %.12g\n", run.v(2).x(), exact);
  CHECK(run.v(2).x() == Approx(exact).epsilon(1e-9));
  // The ledger counts the load's work: w_external = KE.
  const pdamp::EnergyLedger e = run->energy();
  CHECK(e.w_external == Approx(e.ke_particles).epsilon(1e-6));
  CHECK(std::abs(e.balance()) < 1e-6 * e.w_external);
}
