// verification.md item 6: curved walls. A sphere of radius R pressed against the inside of a cylinder of
// radius Rc (a concave wall) touches it like a sphere of effective radius
//   R_eff = 1 / (1/R - 1/Rc) = R Rc / (Rc - R)
// (Hertz contact of two bodies with principal curvatures; Johnson, Contact Mechanics, 1985, section 4.2,
// with the concave surface's curvature negative; Rc along the axis is infinite, and pdamp, like the
// usual DEM treatment, uses the circumferential curvature in a circular-contact Hertz law). So
//   F = 4/3 E* sqrt(R_eff) d^(3/2),   E* = E / (1 - nu^2) against a rigid wall.
// (a) Gravity, axis horizontal, sphere at the bottom: static overlap d = (3 m g / (4 E* sqrt(R_eff)))^(2/3);
//     at that overlap the contact force equals m g (asserted within 1e-6 relative at t = 0 and after the
//     first step). With R_eff = R the same overlap would give a force 1 - sqrt(R/R_eff) ~ 10.6 % smaller,
//     and the overlap computed with R gives a solver force ~ 12 % off m g: both fail the tolerance.
// (b) Centrifugal load m omega^2 r_c about the cylinder's own axis, no gravity: the centre lies at
//     r_c = Rc - R + d from the axis, so 4/3 E* sqrt(R_eff) d^(3/2) = m omega^2 (Rc - R + d), solved by the
//     fixed point d <- (3 m omega^2 (Rc - R + d) / (4 E* sqrt(R_eff)))^(2/3) (contracts by ~ d / r_c).
// (c) With restitution damping (NMODEL 2, COR 0.5), a sphere released 1 um off the wall settles to the
//     static overlap of (a) or (b) within 0.5 % (the R_eff = R overlap is 7.7 % larger).
// Steel sphere R = 1 mm in a cylinder of inner diameter 10 mm (Rc = 5 mm, R_eff = 1.25 mm).
// (The full Hertz solution for a sphere in a cylinder is elliptical, with principal radii R along the axis
// and R_eff around it; this test verifies the circular law with R_eff that the design specifies.)
// Measured: (a) contact force / m g - 1 = +2.1e-10 (axis x and (1, 1, 0)); R_eff = R would give -10.6 % at
// that overlap, and the solver at the overlap computed with R gives +11.8 %. (b) omega = 300 rad/s:
// -4.3e-12; dropping d from r_c would already be -2.8e-6. (c) settled overlap error -1.3e-8 (gravity) and
// +2.3e-10 (centrifugal), against +7.7 % for R_eff = R.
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

constexpr double kRho = 7860.0, kE = 1.93e11, kNu = 0.29, kR = 0.001, kRc = 0.005, kG = 9.81, kOmega = 300.0;
const double kMass = pdamp::sphere_mass(kRho, kR);
const double kEStar = kE / (1.0 - kNu * kNu);  // against a rigid wall
const double kREff = kR * kRc / (kRc - kR);

double hertz(double r_eff, double d) { return 4.0 / 3.0 * kEStar * std::sqrt(r_eff) * d * std::sqrt(d); }
double overlap_for(double force, double r_eff) {
  return std::pow(3.0 * force / (4.0 * kEStar * std::sqrt(r_eff)), 2.0 / 3.0);
}

// Static overlap under the centrifugal load: the fixed point of d = overlap_for(m omega^2 (Rc - R + d)).
double centrifugal_overlap(double r_eff) {
  double d = 0.0;
  for (int k = 0; k < 50; ++k) d = overlap_for(kMass * kOmega * kOmega * (kRc - kR + d), r_eff);
  return d;
}

// The cylinder: a horizontal axis through the origin, on a fixed master node, with its inner length 10 mm;
// the sphere (node 2) straight below the axis, its centre at distance `rho` from it. `axis` is the deck's
// AX, AY, AZ: x, or (1, 1, 0) unnormalised. The centrifugal load spins about the same axis.
const char* const kAxes[] = {"1.0, 0.0, 0.0", "1.0, 1.0, 0.0"};

std::string cylinder_deck(const std::string& axis, double rho, const std::string& load,
                          const std::string& contact = "") {
  return "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n2, 0.0, 0.0, " + num(-rho) +
         "\n*ELEMENT_MASS\n1, 1, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
         "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n"
         "*PART\nballs\n1, 0, 1\n*PART\nwalls\n2, 0, 2\n"
         "*CAVITY_CYLINDER\n1, 1, 2, 0.0, 0.0, 0.0, " +
         axis + "\n" + num(2 * kRc) +
         ", 0.01\n"
         "*PARTICLE_SPHERE\n2, 1, " +
         num(kR) + "\n" + load + contact + "*CONTROL_TERMINATION\n1.0\n*END\n";
}

const std::string kGravity = "*LOAD_BODY_GRAVITY\n0.0, 0.0, " + num(-kG) + "\n";
std::string spin_load(const std::string& axis) {
  return "*LOAD_BODY_CENTRIFUGAL\n" + num(kOmega) + ", 0.0, 0.0, 0.0, " + axis + ", 0\n";
}

// The sphere's offset from the (horizontal) axis: it stays straight below it, so this is (0, 0, z).
double distance_from_axis(DeckRun& run) { return std::hypot(std::hypot(run.x(2).x(), run.x(2).y()), run.x(2).z()); }

// Contact force on the sphere (+z, towards the axis): total force minus the body load at its centre.
double contact_force(DeckRun& run, bool spin) {
  const double body = spin ? kMass * kOmega * kOmega * run.x(2).z() : -kMass * kG;
  return run.force(2).z() - body;
}

}  // namespace

TEST_CASE("Cylinder curvature: static sphere at the bottom under gravity carries m g with R_eff = R Rc/(Rc - R)",
          "[verification][curvature]") {
  for (const char* axis : kAxes) {
    const double mg = kMass * kG;
    const double d = overlap_for(mg, kREff);
    DeckRun run(cylinder_deck(axis, kRc - kR + d, kGravity));
    const double at_start = contact_force(run, false) / mg - 1.0;
    const double lateral = std::hypot(run.force(2).x(), run.force(2).y()) / mg;
    run->step();
    const double after_step = contact_force(run, false) / mg - 1.0;
    // What R_eff = R would give at this overlap, and what the solver gives at the overlap computed with R.
    const double flat_law = hertz(kR, d) / mg - 1.0;
    DeckRun flat(cylinder_deck(axis, kRc - kR + overlap_for(mg, kR), kGravity));
    const double flat_placed = contact_force(flat, false) / mg - 1.0;
    std::printf(
        "cylinder (axis %s), gravity: d = %.6e m; contact force / m g - 1 = %+.3e at t = 0, %+.3e after one step;"
        " with R_eff = R: %+.3e at this overlap, solver at the R overlap %+.3e\n",
        axis, d, at_start, after_step, flat_law, flat_placed);
    INFO("axis " << axis);
    CHECK(std::abs(at_start) < 1e-6);
    CHECK(std::abs(after_step) < 1e-6);
    CHECK(lateral < 1e-12);
    CHECK(std::abs(flat_law) > 1e-6);     // R_eff = R would fail the tolerance ...
    CHECK(std::abs(flat_placed) > 1e-6);  // ... and the solver does not use it
  }
}

TEST_CASE("Cylinder curvature: static sphere under a centrifugal load carries m omega^2 r_c with R_eff",
          "[verification][curvature]") {
  for (const char* axis : kAxes) {
    const double d = centrifugal_overlap(kREff);
    const double r_c = kRc - kR + d;
    const double load = kMass * kOmega * kOmega * r_c;
    DeckRun run(cylinder_deck(axis, r_c, spin_load(axis)));
    const double at_start = contact_force(run, true) / load - 1.0;
    run->step();
    const double after_step = contact_force(run, true) / load - 1.0;
    const double flat_law = hertz(kR, d) / load - 1.0;
    // The fixed point matters at this tolerance: the overlap for r_c = Rc - R gives a force off by ~ d / r_c.
    const double d_fixed_rc = overlap_for(kMass * kOmega * kOmega * (kRc - kR), kREff);
    const double fixed_rc = hertz(kREff, d_fixed_rc) / (kMass * kOmega * kOmega * (kRc - kR + d_fixed_rc)) - 1.0;
    DeckRun flat(cylinder_deck(axis, kRc - kR + centrifugal_overlap(kR), spin_load(axis)));
    const double flat_load = kMass * kOmega * kOmega * (kRc - kR + centrifugal_overlap(kR));
    const double flat_placed = contact_force(flat, true) / flat_load - 1.0;
    std::printf(
        "cylinder (axis %s), centrifugal %g rad/s: d = %.6e m, r_c = %.9e m; contact force / m omega^2 r_c - 1 ="
        " %+.3e at t = 0, %+.3e after one step; with R_eff = R: %+.3e, solver at the R overlap %+.3e;"
        " closed form with r_c = Rc - R: %+.3e\n",
        axis, kOmega, d, r_c, at_start, after_step, flat_law, flat_placed, fixed_rc);
    INFO("axis " << axis);
    CHECK(std::abs(at_start) < 1e-6);
    CHECK(std::abs(after_step) < 1e-6);
    CHECK(std::abs(flat_law) > 1e-6);
    CHECK(std::abs(flat_placed) > 1e-6);
    CHECK(std::abs(fixed_rc) > 1e-6);  // r_c must include d at this tolerance
  }
}

TEST_CASE("Cylinder curvature: a damped sphere released off the wall settles to the R_eff static overlap",
          "[verification][curvature]") {
  const std::string damped = "*CONTACT_PARTICLE\n0.0, 0.0, 1, 0.0, 2, 0.5\n";
  for (bool spin : {false, true}) {
    const double d = spin ? centrifugal_overlap(kREff) : overlap_for(kMass * kG, kREff);
    const double d_flat = spin ? centrifugal_overlap(kR) : overlap_for(kMass * kG, kR);
    DeckRun run(cylinder_deck(kAxes[0], kRc - kR - 1e-6, spin ? spin_load(kAxes[0]) : kGravity, damped));
    const double t_end = spin ? 2e-3 : 5e-3;
    int touches = 0;
    bool touching = false;
    while (run->time() < t_end) {
      run->step();
      const double overlap = kR - (kRc - distance_from_axis(run));
      if (overlap > 0 && !touching) ++touches;
      touching = overlap > 0;
    }
    const double settled = kR - (kRc - distance_from_axis(run));
    const double error = settled / d - 1.0;
    std::printf(
        "cylinder, %s, NMODEL 2 COR 0.5: settled overlap %.6e m vs R_eff closed form %.6e m (error %+.3e),"
        " R_eff = R would give %.6e m (%+.3e); %d impacts, speed at the end %.3e m/s\n",
        spin ? "centrifugal" : "gravity    ", settled, d, error, d_flat, d_flat / d - 1.0, touches, run.v(2).norm());
    INFO((spin ? "centrifugal" : "gravity"));
    CHECK(touches >= 2);  // it did bounce
    CHECK(std::abs(error) < 0.005);
    CHECK(std::abs(d_flat / d - 1.0) > 0.005);
  }
}
