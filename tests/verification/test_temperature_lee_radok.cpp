// Elevated temperature (*CONTROL_TEMPERATURE, *MAT_ADD_TEMPERATURE_CURVES) with the modified
// Lee-Radok contact: a *MAT_VISCOELASTIC_MAXWELL3 sphere strikes a rigid flat wall at 0.5 m/s.
// - At each temperature the impact is the one of a deck whose card holds the interpolated E0, EINF
//   and TAU: the same restitution to the last bit.
// - As T moves, the restitution moves the way the standard linear solid predicts from the values at
//   T: it falls where the loss tangent tan(delta) at the impact's frequency rises, and rises where it
//   falls (glassy -> transition -> rubbery). A run that ignored the curves, or read them backwards,
//   fails.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/sphere.h"
#include "support/curve_arithmetic.h"
#include "support/deck_number.h"
#include "support/run_deck.h"

using pdamp::test::between;
using pdamp::test::box_deck;
using pdamp::test::DeckRun;
using pdamp::test::num;

namespace {

constexpr double kRho = 1200.0, kNu = 0.35, kR = 0.001, kV = 0.5;
const double kMass = pdamp::sphere_mass(kRho, kR);

double hertz_time(double e) {
  const double e_star = e / (1 - kNu * kNu);  // against a rigid wall
  return 2.868 * std::pow(kMass * kMass / (kR * e_star * e_star * kV), 0.2);
}

// The polymer's curves against T: E0 falls, EINF rises, TAU falls by six decades from 20 to 140
// around the geometric mean of the two Hertz times (where the existing Lee-Radok test finds the
// lowest restitution).
const double kTmid = std::sqrt(hertz_time(3.0e9) * hertz_time(1.0e9));
struct Point {
  double t, e0, einf, tau;
};
const std::vector<Point> kCurve = {{20.0, 3.2e9, 0.9e9, 1e3 * kTmid},
                                   {50.0, 3.0e9, 1.0e9, 10.0 * kTmid},
                                   {80.0, 2.8e9, 1.0e9, 0.3 * kTmid},
                                   {110.0, 2.6e9, 1.1e9, 1e-2 * kTmid},
                                   {140.0, 2.5e9, 1.2e9, 1e-3 * kTmid}};

// Curve::value's own arithmetic for a point curve (SFA 1, SFO 1, no offsets), held at the ends.
double interpolate(double t, double Point::*field) {
  if (t <= kCurve.front().t) return kCurve.front().*field;
  if (t >= kCurve.back().t) return kCurve.back().*field;
  size_t k = 1;
  while (kCurve[k].t < t) ++k;
  const Point &a = kCurve[k - 1], &b = kCurve[k];
  return between(t, a.t, a.*field, b.t, b.*field);
}

std::string curve(int id, double Point::*field) {
  std::string text = "*DEFINE_CURVE\n" + std::to_string(id) + "\n";
  for (const Point& p : kCurve) text += num(p.t) + ", " + num(p.*field) + "\n";
  return text;
}

// The sphere's restitution; `material` holds the particle material (MID 1), `extra` what else.
double restitution(const std::string& material, const std::string& extra = "") {
  const std::string deck = box_deck(
      "*NODE\n2, 0.0, 0.0, -0.0989\n*PARTICLE_SPHERE\n2, 1, 0.001\n"
      "*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n*CONTROL_PARTICLE\n0.5\n"
      "*CONTROL_TERMINATION\n1.0\n" +
          extra,
      "-0.1, -0.1, -0.1, 0.1, 0.1, 0.1", material);
  DeckRun run(deck);
  bool touched = false;
  for (int k = 0; k < 20000000; ++k) {
    run->step();
    const double d = kR - (run.x(2).z() + 0.1);
    if (d > 0) touched = true;
    if (touched && d <= 0) break;
  }
  return run.v(2).z() / kV;
}

// At temperature T through the curves.
double restitution_with_curves(double t) {
  const std::string material = "*MAT_VISCOELASTIC_MAXWELL3\n1, " + num(kRho) + ", 3.0e9, 1.0e9, 1.0, " + num(kNu) +
                               "\n*MAT_ADD_TEMPERATURE_CURVES\n1, 11, 12, 13\n" + curve(11, &Point::e0) +
                               curve(12, &Point::einf) + curve(13, &Point::tau);
  return restitution(material, "*CONTROL_TEMPERATURE\n" + num(t) + "\n");
}

// The same impact with the values at T written on the card.
double restitution_on_card(double t) {
  return restitution("*MAT_VISCOELASTIC_MAXWELL3\n1, " + num(kRho) + ", " + num(interpolate(t, &Point::e0)) + ", " +
                     num(interpolate(t, &Point::einf)) + ", " + num(interpolate(t, &Point::tau)) + ", " + num(kNu) +
                     "\n");
}

// The standard linear solid's loss tangent at the impact's frequency w = pi / t_c (a half sine
// lasting the Hertz time with the modulus between E0 and EINF): the share of the work lost.
double loss_tangent(double t) {
  const double e0 = interpolate(t, &Point::e0), einf = interpolate(t, &Point::einf), tau = interpolate(t, &Point::tau);
  const double w = M_PI / std::sqrt(hertz_time(e0) * hertz_time(einf));
  const double wt = w * tau;
  return (e0 - einf) * wt / (einf + e0 * wt * wt);
}

}  // namespace

TEST_CASE("temperature: a Lee-Radok impact at T is the impact with the values at T on the card",
          "[verification][temperature]") {
  for (double t : {35.0, 80.0, 97.25, 150.0}) {  // between points, on one, and held past the last
    INFO("T = " << t);
    const double with_curves = restitution_with_curves(t), on_card = restitution_on_card(t);
    std::printf("temperature T = %-6g COR through the curves %.12f, with the values on the card %.12f\n", t,
                with_curves, on_card);
    CHECK(with_curves == on_card);
  }
}

TEST_CASE("temperature: the restitution moves with T as the interpolated E0, EINF and TAU predict",
          "[verification][temperature]") {
  const std::vector<double> temperatures = {20.0, 35.0, 50.0, 65.0, 80.0, 95.0, 110.0, 125.0, 140.0};
  std::vector<double> cor, tan_delta;
  for (double t : temperatures) {
    cor.push_back(restitution_with_curves(t));
    tan_delta.push_back(loss_tangent(t));
    std::printf("temperature T = %-5g TAU/T_mid = %-9.3g tan(delta) %.4f  COR %.5f\n", t,
                interpolate(t, &Point::tau) / kTmid, tan_delta.back(), cor.back());
  }
  // Wherever the loss tangent changes clearly between neighbouring temperatures, the restitution
  // moves the other way.
  int checked = 0;
  for (size_t k = 0; k + 1 < temperatures.size(); ++k) {
    if (std::abs(std::log(tan_delta[k + 1] / tan_delta[k])) < 0.2) continue;
    INFO("T " << temperatures[k] << " -> " << temperatures[k + 1] << ": tan(delta) " << tan_delta[k] << " -> "
              << tan_delta[k + 1] << ", COR " << cor[k] << " -> " << cor[k + 1]);
    CHECK((tan_delta[k + 1] > tan_delta[k]) == (cor[k + 1] < cor[k]));
    ++checked;
  }
  CHECK(checked >= 5);
  // Glassy and rubbery ends are nearly elastic; the transition in between loses much more.
  const double lowest = *std::min_element(cor.begin(), cor.end());
  CHECK(cor.front() > lowest + 0.1);
  CHECK(cor.back() > lowest + 0.1);
}
