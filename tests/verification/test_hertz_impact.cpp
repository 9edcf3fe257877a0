// verification.md item 1: Hertz normal impact, sphere-sphere and sphere-rigid flat wall, against the
// closed forms (Johnson, Contact Mechanics, 1985, section 11.4):
//   peak overlap  d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
//   peak force    F_max = 4/3 E* sqrt(R*) d_max^(3/2)
//   contact time  T     = 2.868 (m*^2 / (R* E*^2 v))^(1/5)     (2.94 d_max / v)
// within 0.5 % at the default time step, and restitution 1 within 1e-4.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/sphere.h"
#include "support/run_deck.h"

using pdamp::Vec3;
using pdamp::test::box_deck;
using pdamp::test::DeckRun;

namespace {

constexpr double kRho = 7860.0, kE = 1.93e11, kNu = 0.29, kR = 0.001;

struct ImpactResult {
  double peak_overlap = 0.0, peak_force = 0.0, contact_time = 0.0, restitution = 0.0;
  int steps_in_contact = 0;
};

// Steps until the contact has opened again; the contact time is taken between the interpolated
// zero crossings of the overlap.
template <typename Overlap, typename Force, typename Speed>
ImpactResult measure(DeckRun& run, Overlap overlap, Force force, Speed speed) {
  ImpactResult r;
  const double v0 = speed();
  double prev = overlap(), t_prev = run->time(), t_start = -1.0;
  for (int k = 0; k < 10000000; ++k) {
    run->step();
    const double d = overlap();
    if (d > 0 && prev <= 0) t_start = t_prev + (run->time() - t_prev) * (-prev) / (d - prev);
    if (d > 0) {
      ++r.steps_in_contact;
      r.peak_overlap = std::max(r.peak_overlap, d);
      r.peak_force = std::max(r.peak_force, force());
    }
    if (d <= 0 && prev > 0) {
      const double t_end = t_prev + (run->time() - t_prev) * prev / (prev - d);
      r.contact_time = t_end - t_start;
      break;
    }
    prev = d;
    t_prev = run->time();
  }
  r.restitution = speed() / v0;
  return r;
}

void check_against_hertz(const ImpactResult& r, double m_eff, double r_eff, double e_eff, double v) {
  const double d_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  const double f_max = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(d_max, 1.5);
  const double t_c = 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
  INFO("steps in contact " << r.steps_in_contact);
  CHECK(r.peak_overlap == Approx(d_max).epsilon(0.005));
  CHECK(r.peak_force == Approx(f_max).epsilon(0.005));
  CHECK(r.contact_time == Approx(t_c).epsilon(0.005));
  CHECK(std::abs(r.restitution - 1.0) < 1e-4);
}

}  // namespace

TEST_CASE("Hertz impact: sphere on sphere matches the closed form", "[verification][hertz]") {
  for (double v : {0.1, 1.0}) {
    INFO("impact speed " << v);
    const std::string deck = box_deck(
        "*NODE\n2, -0.0015, 0.0, 0.0\n3, 0.0015, 0.0, 0.0\n*PARTICLE_SPHERE\n2, 1, 0.001\n3, 1, 0.001\n"
        "*INITIAL_VELOCITY_NODE\n2, " +
        std::to_string(v / 2) + "\n3, " + std::to_string(-v / 2) + "\n*CONTROL_PARTICLE\n" + std::to_string(v) +
        "\n*CONTROL_TERMINATION\n1.0\n");
    DeckRun run(deck);
    const ImpactResult r = measure(
        run, [&] { return 2 * kR - (run.x(3) - run.x(2)).norm(); }, [&] { return run.force(2).norm(); },
        [&] { return (run.v(2) - run.v(3)).norm(); });
    const double m = pdamp::sphere_mass(kRho, kR);
    const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
    check_against_hertz(r, m / 2, kR / 2, e_star, v);
  }
}

TEST_CASE("Hertz impact: sphere on a rigid flat wall matches the closed form", "[verification][hertz]") {
  const double v = 0.5;
  // The floor of the box is z = -0.1; the sphere starts 0.5 mm above it, moving down.
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.0985\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n*CONTROL_PARTICLE\n0.5\n"
      "*CONTROL_TERMINATION\n1.0\n");
  DeckRun run(deck);
  const ImpactResult r = measure(
      run, [&] { return kR - (run.x(2).z() + 0.1); }, [&] { return run.force(2).norm(); },
      [&] { return run.v(2).norm(); });
  const double m = pdamp::sphere_mass(kRho, kR);
  check_against_hertz(r, m, kR, kE / (1.0 - kNu * kNu), v);  // the rigid wall: E* = E / (1 - nu^2)
}

TEST_CASE("Hertz impact with stiffness scaling SFS: the closed form of the scaled modulus, and a longer step",
          "[verification][hertz]") {
  const double v = 0.5;
  for (double sfs : {0.1, 0.01}) {
    INFO("SFS " << sfs);
    const std::string deck = box_deck(
        "*NODE\n2, 0.0, 0.0, -0.0985\n*PARTICLE_SPHERE\n2, 1, 0.001\n*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n"
        "*CONTROL_PARTICLE\n0.5\n*CONTACT_PARTICLE\n0.0, 0.0, 1, 0.0, 1, 1.0, 0.0, " +
        std::to_string(sfs) + "\n*CONTROL_TERMINATION\n1.0\n");
    DeckRun run(deck);
    const ImpactResult r = measure(
        run, [&] { return kR - (run.x(2).z() + 0.1); }, [&] { return run.force(2).norm(); },
        [&] { return run.v(2).norm(); });
    const double m = pdamp::sphere_mass(kRho, kR);
    check_against_hertz(r, m, kR, sfs * kE / (1.0 - kNu * kNu), v);
    // Contact time and step both grow as SFS^(-2/5) (the Rayleigh time, softened alike, as SFS^(-1/2)).
    DeckRun unscaled(
        box_deck("*NODE\n2, 0.0, 0.0, -0.0985\n*PARTICLE_SPHERE\n2, 1, 0.001\n*CONTROL_PARTICLE\n0.5\n"
                 "*CONTROL_TERMINATION\n1.0\n"));
    CHECK(run.step.contact_time / unscaled.step.contact_time == Approx(std::pow(sfs, -0.4)).epsilon(1e-12));
    CHECK(run.step.rayleigh_time / unscaled.step.rayleigh_time == Approx(std::pow(sfs, -0.5)).epsilon(1e-12));
  }
}
