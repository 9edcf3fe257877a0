// verification.md item 9: a closed system. No springs, no gravity, elastic frictionless particles
// (NMODEL 1 Hertz, FRIC 0), a free master node with mass carrying a box cavity; particles and node
// start with velocities.
// - Total momentum sum m_i v_i + M V is constant to round-off: every contact force acts equally and
//   oppositely on two particles or on a particle and the cavity (whose reaction the node takes), and
//   velocity Verlet changes each momentum by dt/2 (F_n + F_n+1), so the sum changes by nothing.
// - Total energy ke_particles + ke_structure + pe_contact (solver.energy()) drifts below 1e-4
//   relative over 1e5 steps. Velocity Verlet does not conserve energy exactly through a Hertz
//   impact: the error of each impact has either sign and scales as (dt / t_c)^2.5 (the force's
//   d^(3/2) onset is not smooth), ~8e-5 of the impact's energy at the default 50 steps per contact;
//   errors of many impacts partly cancel.
// With springs (two master nodes on springs to ground, coupled by *ELEMENT_SPRING) momentum is not
// conserved, but it changes by exactly the impulse of the ground springs, and the particles and
// cavities still obey action = reaction: the particles' wall forces sum to minus the cavities'
// forces (solver.cavity_force()), which are the node reactions (history columns N.rx N.ry N.rz).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/sphere.h"
#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::Vec3;
using pdamp::test::DeckRun;
using pdamp::test::num;

namespace {

constexpr double kR = 0.003, kRho = 7860.0;
const double kMass = pdamp::sphere_mass(kRho, kR);

// A deterministic, varied velocity of about `speed` for particle i.
Vec3 velocity(int i, double speed) {
  return speed * Vec3(std::cos(1.3 * i + 0.2), std::sin(2.1 * i + 0.5), std::cos(0.7 * i + 1.0));
}

// n x n x n spheres spaced s around (cx, 0, 0), node ids first_id.., with velocities; appended to
// the *NODE, *PARTICLE_SPHERE and *INITIAL_VELOCITY_NODE texts.
void lattice(double cx, double s, int n, int first_id, double speed, std::string& nodes, std::string& spheres,
             std::string& velocities) {
  int id = first_id;
  const double half = 0.5 * (n - 1);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c, ++id) {
        nodes += std::to_string(id) + ", " + num(cx + (a - half) * s) + ", " + num((b - half) * s) + ", " +
                 num((c - half) * s) + "\n";
        spheres += std::to_string(id) + ", 1, " + num(kR) + "\n";
        const Vec3 v = velocity(id, speed);
        velocities += std::to_string(id) + ", " + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "\n";
      }
}

const std::string kMaterials =
    "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n*PART\nwalls\n2, "
    "0, 2\n"
    "*CONTACT_PARTICLE\n0.0, 0.0, 1, 0.0, 1, 1.0\n";

// The free master node (M = 0.05 kg, no constraint, no spring) with a 24 mm box and 8 spheres of 3 mm.
std::string free_box(double tssfac, long long steps) {
  std::string nodes = "1, 0.0, 0.0, 0.0\n", spheres, velocities = "1, 0.05, -0.1, 0.08\n";
  lattice(0.0, 0.0075, 3, 101, 0.8, nodes, spheres, velocities);
  return "*KEYWORD\n*NODE\n" + nodes + "*ELEMENT_MASS\n1, 1, 0.05\n" + kMaterials +
         "*CAVITY_BOX\n1, 1, 2, -0.0125, -0.0125, -0.0125, 0.0125, 0.0125, 0.0125\n*PARTICLE_SPHERE\n" + spheres +
         "*INITIAL_VELOCITY_NODE\n" + velocities + "*CONTROL_TIMESTEP\n0.0, " + num(tssfac) +
         "\n*CONTROL_TERMINATION\n1.0e3, " + std::to_string(steps) + "\n*END\n";
}

Vec3 momentum(const DeckRun& run) {
  Vec3 p = Vec3::Zero();
  const pdamp::ParticleState& s = run.solver->particles();
  for (size_t k = 0; k < s.size(); ++k) p += s.mass[k] * s.v[k];
  for (const pdamp::StructuralNode& n : run.solver->structure().nodes) p += n.mass * n.v;
  return p;
}
double momentum_scale(const DeckRun& run) {
  double p = 0.0;
  const pdamp::ParticleState& s = run.solver->particles();
  for (size_t k = 0; k < s.size(); ++k) p += s.mass[k] * s.v[k].norm();
  for (const pdamp::StructuralNode& n : run.solver->structure().nodes) p += n.mass * n.v.norm();
  return p;
}
double total_energy(const pdamp::EnergyLedger& e) { return e.ke_particles + e.ke_structure + e.pe_contact; }

struct ClosedRun {
  double dt = 0, worst_momentum = 0, end_drift = 0, worst_drift = 0, worst_balance = 0, worst_ledger = 0;
  long long contact_steps = 0, impacts = 0;
};

ClosedRun closed_run(double tssfac, long long steps) {
  DeckRun run(free_box(tssfac, steps));
  ClosedRun r;
  r.dt = run->dt();
  const Vec3 p0 = momentum(run);
  const double scale = momentum_scale(run), e0 = total_energy(run->energy());
  size_t contacts_before = 0;
  while (!run->finished()) {
    run->step();
    r.worst_momentum = std::max(r.worst_momentum, (momentum(run) - p0).norm() / scale);
    const pdamp::EnergyLedger e = run->energy();
    const double drift = std::abs(total_energy(e) / e0 - 1);
    r.worst_balance = std::max(r.worst_balance, std::abs(e.balance()) / e0);
    // The ledger integrates the contact work with the trapezoidal rule on half-step velocities, as
    // velocity Verlet moves the bodies; the kinetic energy then differs from it by exactly
    // dt^2 / 8 sum |F|^2 / m over the forces now (a boundary term, zero once the contacts open):
    // with it the balance closes to round-off.
    double boundary = 0.0;
    const pdamp::ParticleState& s = run->particles();
    for (size_t k = 0; k < s.size(); ++k) boundary += s.force[k].squaredNorm() * s.inv_mass[k];
    for (const pdamp::StructuralNode& n : run->structure().nodes) boundary += n.force.squaredNorm() / n.mass;
    boundary *= run->dt() * run->dt() / 8.0;
    r.worst_ledger = std::max(r.worst_ledger, std::abs(e.balance() + boundary) / e0);
    r.worst_drift = std::max(r.worst_drift, drift);
    r.end_drift = drift;
    const size_t contacts = run->active_contacts();
    if (contacts > 0) ++r.contact_steps;
    if (contacts > contacts_before) r.impacts += static_cast<long long>(contacts - contacts_before);
    contacts_before = contacts;
  }
  return r;
}

}  // namespace

TEST_CASE("closed system: momentum constant to round-off, energy drift below 1e-4 over 1e5 steps",
          "[verification][structure]") {
  const ClosedRun r = closed_run(1.0, 100000);
  std::printf(
      "closed system, default step (TSSFAC 1) dt %.4g: %lld impacts (contacts opened), %lld steps with a "
      "contact; momentum error <= %.3g of the momentum scale; energy drift at the end %.3g, largest in "
      "between %.3g; ledger |e_balance| <= %.3g of the energy, %.3g with the Verlet boundary term dt^2/8 sum |F|^2/m\n",
      r.dt, r.impacts, r.contact_steps, r.worst_momentum, r.end_drift, r.worst_drift, r.worst_balance, r.worst_ledger);
  CHECK(r.impacts > 100);  // enough impacts to mean something
  CHECK(r.worst_momentum < 1e-12);
  CHECK(r.end_drift < 1e-4);
  // Between impacts' ends the energy also carries the Verlet error of the contacts still open
  // (O((w dt)^2) of their energy, not a drift); at the default step it too stays below 1e-4.
  CHECK(r.worst_drift < 1e-4);
  CHECK(r.worst_ledger < 1e-10);  // the drift is booked, exactly, as the contacts' (numerical) dissipation
}

TEST_CASE(
    "two master nodes on springs: action = reaction between particles and cavities, momentum changes by "
    "the ground springs' impulse",
    "[verification][structure]") {
  // Node 1 (0.05 kg) on springs to ground along x, y, z; node 2 (0.08 kg, 0.1 m along x) on a spring
  // to ground along z; *ELEMENT_SPRING couples them along x, y, z. Each carries a box with 8 spheres.
  std::string nodes = "1, 0.0, 0.0, 0.0\n2, 0.1, 0.0, 0.0\n", spheres,
              velocities = "1, 0.05, -0.1, 0.08\n2, -0.03, 0.07, 0.02\n";
  lattice(0.0, 0.012, 2, 101, 0.8, nodes, spheres, velocities);
  lattice(0.1, 0.012, 2, 201, 0.6, nodes, spheres, velocities);
  const std::string deck =
      "*KEYWORD\n*NODE\n" + nodes +
      "*ELEMENT_MASS\n1, 1, 0.05\n2, 2, 0.08\n*ELEMENT_SPRING_GROUND\n1, 1, 1, 2000.0, 0.5\n"
      "2, 1, 2, 2500.0, 0.5\n3, 1, 3, 3000.0, 0.3\n4, 2, 3, 1000.0, 0.2\n*ELEMENT_SPRING\n5, 1, 2, 1, 3000.0, 0.2\n"
      "6, 1, 2, 2, 1500.0, 0.1\n7, 1, 2, 3, 2000.0, 0.0\n" +
      kMaterials +
      "*CAVITY_BOX\n1, 1, 2, -0.012, -0.012, -0.012, 0.012, 0.012, 0.012\n2, 2, 2, 0.088, -0.012, -0.012, 0.112, "
      "0.012, "
      "0.012\n*PARTICLE_SPHERE\n" +
      spheres + "*INITIAL_VELOCITY_NODE\n" + velocities + "*CONTROL_TERMINATION\n1.0e3, 30000\n*END\n";
  DeckRun run(deck);
  const double dt = run->dt();
  // External force now: everything the particles and nodes feel, which leaves only the ground springs
  // (contact and node-to-node spring forces cancel in the sum).
  auto external = [&] {
    Vec3 f = Vec3::Zero();
    const pdamp::ParticleState& s = run->particles();
    for (size_t k = 0; k < s.size(); ++k) f += s.force[k];
    for (const pdamp::StructuralNode& n : run->structure().nodes) f += n.force;
    return f;
  };
  const Vec3 p0 = momentum(run);
  const double scale = momentum_scale(run);
  Vec3 impulse = Vec3::Zero(), f_prev = external();
  double worst_action = 0, worst_node = 0, worst_momentum = 0, largest_wall = 0;
  long long wall_steps = 0;
  while (!run->finished()) {
    run->step();
    const pdamp::ParticleState& s = run->particles();
    Vec3 on_particles = Vec3::Zero(), on_cavities = Vec3::Zero(), reactions = Vec3::Zero();
    double force_scale = 0.0;
    for (size_t k = 0; k < s.size(); ++k) on_particles += s.force[k], force_scale += s.force[k].norm();
    for (const Vec3& f : run->cavity_force()) on_cavities += f, force_scale += f.norm();
    const auto& n = run->structure().nodes;
    for (const pdamp::StructuralNode& node : n) reactions += node.reaction;
    if (run->cavity_force()[0].norm() + run->cavity_force()[1].norm() > 0) {
      ++wall_steps;
      largest_wall = std::max(largest_wall, on_cavities.norm());
      worst_action = std::max(worst_action, (on_particles + on_cavities).norm() / force_scale);
    }
    // Each node's reaction is its cavity's force (one cavity per node), and so their sums.
    worst_node = std::max({worst_node, (n[0].reaction - run->cavity_force()[0]).norm(),
                           (n[1].reaction - run->cavity_force()[1]).norm(), (reactions - on_cavities).norm()});
    // Momentum: P_n+1 - P_n = dt/2 (F_n + F_n+1), F the external (ground spring) force.
    const Vec3 f_now = external();
    impulse += 0.5 * dt * (f_prev + f_now);
    f_prev = f_now;
    worst_momentum = std::max(worst_momentum, (momentum(run) - p0 - impulse).norm() / scale);
  }
  const Vec3 p_end = momentum(run);
  std::printf(
      "two master nodes: %lld steps with wall contacts (largest cavity force %.3g N); action + reaction <= "
      "%.3g of the force scale; node reaction - cavity force <= %.3g N; momentum change %.3g of the scale, "
      "minus the ground springs' impulse %.3g\n",
      wall_steps, largest_wall, worst_action, worst_node, (p_end - p0).norm() / scale, worst_momentum);
  CHECK(wall_steps > 1000);
  CHECK(worst_action < 1e-12);
  CHECK(worst_node == 0.0);
  CHECK((p_end - p0).norm() / scale > 1e-3);  // the ground takes momentum: not conserved
  CHECK(worst_momentum < 1e-12);
}
