// verification.md item 10: the energy ledger in dissipative runs. deck.md section 4:
//   e_balance = w_external - (stored + dissipated - initial stored), ~0 in a sound run,
// checked as |e_balance| / max(w_external, initial stored) < 1e-3 at every energy output (here every
// 1 ms of simulated time, as a *DATABASE_GLSTAT would write it) and at the end, in three runs that
// dissipate much more than they started with:
//   (a) a master node on a spring and dashpot, released displaced and forced near resonance by
//       *LOAD_NODE_SINE, carrying a box of 16 spheres: friction 0.3 (Coulomb), NMODEL 2 COR 0.7, gravity;
//   (b) the same with TMODEL 3 (Mindlin tangential spring with a Coulomb limit);
//   (c) a box shaken by prescribed motion (*BOUNDARY_PRESCRIBED_MOTION_NODE: displacement on a node
//       without mass, and velocity on a node with mass) with 16 Lee-Radok viscoelastic spheres
//       (*MAT_VISCOELASTIC_MAXWELL3), friction 0.2, gravity.
// Each dissipation entry that must be positive is: the dashpot, friction and the normal laws'.
// The spheres are soft (E = 2 GPa) to keep the step, and the test, short.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::Vec3;
using pdamp::test::DeckRun;
using pdamp::test::num;

namespace {

constexpr double kR = 0.0025, kMassNode = 0.1, kK = 3553.0;  // sqrt(k / M) / 2 pi = 30 Hz
constexpr int kSpheres = 16;

// 16 spheres on a 2 x 2 x 4 lattice in a 30 mm box, with varied velocities of ~0.3 m/s.
std::string spheres() {
  std::string nodes = "*NODE\n1, 0.0, 0.0, 0.0\n", list = "*PARTICLE_SPHERE\n", velocities;
  int id = 101;
  for (double x : {-0.006, 0.006})
    for (double y : {-0.006, 0.006})
      for (double z : {-0.009, -0.003, 0.003, 0.009}) {
        nodes += std::to_string(id) + ", " + num(x) + ", " + num(y) + ", " + num(z) + "\n";
        list += std::to_string(id) + ", 1, " + num(kR) + "\n";
        velocities += std::to_string(id) + ", " + num(0.3 * std::cos(1.3 * id)) + ", " + num(0.3 * std::sin(2.1 * id)) +
                      ", " + num(0.3 * std::cos(0.7 * id + 1)) + ", " + num(50.0 * std::sin(id)) + ", 0.0, " +
                      num(30.0 * std::cos(id)) + "\n";
        ++id;
      }
  return nodes + list + "*INITIAL_VELOCITY_NODE\n" + velocities;
}

// The materials (the spheres' `material`, rigid walls), parts, the 30 mm box on node 1 and gravity.
std::string box(const std::string& material) {
  return material +
         "*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n*PART\nbox\n2, 0, 2\n"
         "*CAVITY_BOX\n1, 1, 2, -0.015, -0.015, -0.015, 0.015, 0.015, 0.015\n*LOAD_BODY_GRAVITY\n0.0, 0.0, -9.81\n";
}

// (a), (b): the master node on its spring and dashpot (2 % of critical), released 2 mm up and forced
// at 29 Hz (near the resonance with the spheres' mass) with 0.5 N.
std::string forced(int tmodel, double t_end) {
  const double c = 2.0 * 0.02 * std::sqrt(kK * kMassNode);
  return "*KEYWORD\n" + spheres() + box("*MAT_ELASTIC\n1, 7860.0, 2.0e9, 0.3\n") + "*ELEMENT_MASS\n1, 1, " +
         num(kMassNode) + "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " + num(kK) + ", " + num(c) +
         "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n"
         "*CONTACT_PARTICLE\n0.3, 0.3, " +
         std::to_string(tmodel) +
         ", 0.0, 2, 0.7\n*LOAD_NODE_SINE\n1, 3, 0.5, 29.0\n"
         "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, 0.002\n*CONTROL_TERMINATION\n" +
         num(t_end) + ",\n*END\n";
}

// (c): the box moves 1 mm sin(2 pi 30 t) along z (3.6 g): by displacement (VAD 2) on a node without mass
// (all translations held), or by velocity (VAD 0, 0.1885 sin(2 pi 30 t), a 2 mm peak-to-peak motion
// from 0 up) on a node with a mass, whose kinetic energy the prescribed motion also supplies.
std::string shaken(double t_end, bool by_velocity) {
  const std::string motion = by_velocity
                                 ? "*ELEMENT_MASS\n1, 1, 0.1\n*BOUNDARY_PRESCRIBED_MOTION_NODE\n1, 3, 0, 10, 1.0\n"
                                   "*DEFINE_CURVE_FUNCTION\n10\n0.001*2*pi*30*sin(2*pi*30*TIME)\n"
                                 : "*BOUNDARY_PRESCRIBED_MOTION_NODE\n1, 3, 2, 10, 1.0\n"
                                   "*DEFINE_CURVE_FUNCTION\n10\n0.001*sin(2*pi*30*TIME)\n";
  return "*KEYWORD\n" + spheres() + box("*MAT_VISCOELASTIC_MAXWELL3\n1, 7860.0, 2.0e9, 5.0e8, 5.0e-5, 0.3\n") +
         "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n" + motion + "*CONTACT_PARTICLE\n0.2, 0.2, 1, 0.0, 1\n" +
         "*CONTROL_TERMINATION\n" + num(t_end) + ",\n*END\n";
}

struct LedgerRun {
  double worst = 0.0;  // largest |e_balance| / max(w_external, initial stored) over the outputs
  int outputs = 0;
  double most_negative_dashpot = 0.0, most_negative_friction = 0.0;  // over the outputs, relative to the scale
  double late_amplitude = 0.0;  // largest |u_z| of the master node over the second half
  pdamp::EnergyLedger end;
};

LedgerRun run_ledger(const std::string& deck, double output_dt) {
  DeckRun run(deck);
  LedgerRun r;
  double next = output_dt;
  auto output = [&] {
    const pdamp::EnergyLedger e = run->energy();
    const double scale = std::max(e.w_external, e.initial_stored);
    r.worst = std::max(r.worst, std::abs(e.balance()) / scale);
    r.most_negative_dashpot = std::min(r.most_negative_dashpot, e.e_dashpot / scale);
    r.most_negative_friction = std::min({r.most_negative_friction, e.e_pp_friction / scale, e.e_pw_friction / scale});
    ++r.outputs;
    r.end = e;
  };
  while (!run->finished()) {
    run->step();
    if (run->time() > 0.5 * run->model().controls.end_time)
      r.late_amplitude = std::max(r.late_amplitude, std::abs(run->structure().nodes[0].u.z()));
    if (run->time() >= next - 0.5 * run->dt()) {
      output();
      next += output_dt;
    }
  }
  output();
  std::printf(
      "  dt %.4g, %lld steps, %d outputs: worst |e_balance| / max(w_external, initial stored) = %.3g; "
      "box amplitude over the second half %.3g mm\n",
      run->dt(), run->steps(), r.outputs, r.worst, 1e3 * r.late_amplitude);
  const pdamp::EnergyLedger& e = r.end;
  std::printf(
      "  initial stored %.5g J, w_external %.5g J, stored now %.5g J, dissipated %.5g J: dashpot %.5g, "
      "pp normal %.5g, pp friction %.5g, pw normal %.5g, pw friction %.5g; e_balance %.3g J\n",
      e.initial_stored, e.w_external, e.stored(), e.dissipated(), e.e_dashpot, e.e_pp_normal, e.e_pp_friction,
      e.e_pw_normal, e.e_pw_friction, e.balance());
  return r;
}

void check_dissipative(const LedgerRun& r, bool dashpot) {
  const pdamp::EnergyLedger& e = r.end;
  const double scale = std::max(e.w_external, e.initial_stored);
  CHECK(r.worst < 1e-3);
  CHECK(std::abs(e.balance()) / scale < 1e-3);
  // A lot was dissipated: several times what the run started with, and the particles took a real share.
  CHECK(e.dissipated() > 3.0 * e.initial_stored);
  const double particles = e.e_pp_normal + e.e_pp_friction + e.e_pw_normal + e.e_pw_friction;
  CHECK(particles > 0.1 * e.dissipated());
  // Each mechanism dissipates (never a net source).
  if (dashpot) CHECK(e.e_dashpot > 0.0);
  CHECK(e.e_pp_friction > 0.0);
  CHECK(e.e_pw_friction > 0.0);
  CHECK(e.e_pp_normal > 0.0);
  CHECK(e.e_pw_normal > 0.0);
  CHECK(r.most_negative_dashpot >= 0.0);
  CHECK(r.most_negative_friction > -1e-6);
  std::printf("  lowest over the outputs, relative to the scale: dashpot %.3g, friction %.3g\n",
              r.most_negative_dashpot, r.most_negative_friction);
}

}  // namespace

TEST_CASE("energy ledger: forced master node with a damper, Coulomb friction, COR 0.7, gravity",
          "[verification][structure]") {
  std::printf("energy ledger (a), TMODEL 1 Coulomb, NMODEL 2 COR 0.7:\n");
  const LedgerRun r = run_ledger(forced(1, 2.0), 1.0e-3);
  check_dissipative(r, true);
}

TEST_CASE("energy ledger: forced master node with a damper, Mindlin tangential spring", "[verification][structure]") {
  std::printf("energy ledger (b), TMODEL 3 Mindlin, NMODEL 2 COR 0.7:\n");
  const LedgerRun r = run_ledger(forced(3, 2.0), 1.0e-3);
  check_dissipative(r, true);
}

TEST_CASE("energy ledger: a shaken box of Lee-Radok viscoelastic spheres", "[verification][structure]") {
  for (bool by_velocity : {false, true}) {
    std::printf("energy ledger (c), prescribed %s, Lee-Radok spheres, friction 0.2:\n",
                by_velocity ? "velocity, node with mass" : "displacement, node without mass");
    INFO((by_velocity ? "prescribed velocity" : "prescribed displacement"));
    const LedgerRun r = run_ledger(shaken(1.5, by_velocity), 1.0e-3);
    check_dissipative(r, false);
    CHECK(r.end.e_dashpot == 0.0);  // no dashpot in the deck
  }
}

// Outside [BIRTH, DEATH] a prescribed DOF of a node with mass is free (begin_step and finish_forces
// treat it so), but Structure::end_step (structure.cpp, the line
// `if (s.mode[d] == DofMode::Free && s.mass > 0.0) s.v[d] = ...`) gives the second half kick only to
// DofMode::Free, so such a DOF gets one half kick per step and moves under half its force: a node on a
// spring vibrates at sqrt(k / 2m). Measured: released from x0 with BIRTH after the end, the error
// against x0 cos(wn t) reaches 1.95 x0 (3e-6 x0 without the prescribed motion). Fix: in end_step
// update every DOF that is not Fixed, `if (s.mode[d] != DofMode::Fixed && s.mass > 0.0)`: for an
// inactive prescribed DOF accel = F / m (free), for an active one accel is the predicted
// (v(n+3/2) - v(n+1/2)) / dt, which also gives the full-step velocity of the next test (both tests
// pass with it, and so does the rest of the suite).
TEST_CASE("energy ledger: a prescribed DOF before its BIRTH is free (a node on a spring vibrates at sqrt(k/m))",
          "[verification][structure]") {
  const double k = 4.0e4, mass = 1.0, x0 = 0.001, wn = std::sqrt(k / mass);
  const std::string deck =
      "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(mass) + "\n*ELEMENT_SPRING_GROUND\n1, 1, 3, " +
      num(k) +
      "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n"
      "*BOUNDARY_PRESCRIBED_MOTION_NODE\n1, 3, 2, 10, 1.0, 0, 0.0, 1.0\n*DEFINE_CURVE\n10\n0.0, 0.0\n1.0, 0.0\n"
      "*INITIAL_DISPLACEMENT_NODE\n1, 0.0, 0.0, " +
      num(x0) + "\n*CONTROL_TIMESTEP\n1.0e-5,\n*CONTROL_TERMINATION\n0.1,\n*END\n";
  DeckRun run(deck);
  double worst = 0.0, worst_balance = 0.0;
  while (!run->finished()) {
    run->step();
    worst = std::max(worst, std::abs(run->structure().nodes[0].u.z() - x0 * std::cos(wn * run->time())));
    const pdamp::EnergyLedger e = run->energy();
    worst_balance = std::max(worst_balance, std::abs(e.balance()) / std::max(e.w_external, e.initial_stored));
  }
  std::printf(
      "prescribed DOF before BIRTH: max |u - x0 cos(wn t)| = %.3g x0; worst |e_balance| / initial stored %.3g\n",
      worst / x0, worst_balance);
  CHECK(worst < 1e-3 * x0);
  CHECK(worst_balance < 1e-3);
}

// A node with mass on a prescribed velocity, alone: its velocity at t should be the curve's at t, and
// the ledger should close to O(dt^2) (the constraint's work is exactly the kinetic energy it gives).
// Now the structure keeps a prescribed DOF's velocity at the half step, v = (u(t) - u(t - dt)) / dt =
// curve(t - dt/2) (structure.cpp begin_step sets v = v_half; end_step updates free DOFs only), so the
// reported velocity lags half a step and ke_structure = 1/2 m v_half^2 differs from the work by
// 1/2 m v a dt, first order in dt (measured: 9.4e-4 of the largest kinetic energy at dt = 1e-5;
// with v = v_half + dt/2 a, the full-step velocity, it is ~1e-6). In the shaken-box run above this
// is what puts |e_balance| / scale at 4.0e-4 with the massive node (5.5e-5 with the full-step velocity).
TEST_CASE("energy ledger: a prescribed velocity on a node with mass is reported at the full step",
          "[verification][structure]") {
  const double amplitude = 0.001 * 2 * M_PI * 30, mass = 0.1, dt = 1.0e-5;
  const std::string deck =
      "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n*ELEMENT_MASS\n1, 1, " + num(mass) +
      "\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n*BOUNDARY_PRESCRIBED_MOTION_NODE\n1, 3, 0, 10, 1.0\n"
      "*DEFINE_CURVE_FUNCTION\n10\n0.001*2*pi*30*sin(2*pi*30*TIME)\n*CONTROL_TIMESTEP\n" +
      num(dt) + ",\n*CONTROL_TERMINATION\n0.1,\n*END\n";
  DeckRun run(deck);
  double worst_velocity = 0.0, worst_balance = 0.0;
  while (!run->finished()) {
    run->step();
    const double v = amplitude * std::sin(2 * M_PI * 30 * run->time());
    worst_velocity = std::max(worst_velocity, std::abs(run->structure().nodes[0].v.z() - v));
    worst_balance = std::max(worst_balance, std::abs(run->energy().balance()));
  }
  const double ke_max = 0.5 * mass * amplitude * amplitude;
  std::printf(
      "prescribed velocity on a node with mass: |v - curve(t)| <= %.3g of the amplitude; |e_balance| <= %.3g "
      "of the largest kinetic energy\n",
      worst_velocity / amplitude, worst_balance / ke_max);
  CHECK(worst_velocity < 1e-5 * amplitude);
  CHECK(worst_balance < 1e-5 * ke_max);
}
