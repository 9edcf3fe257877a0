// post/sine_fit.h: a + b cos(w (t - t0)) + c sin(w (t - t0)) is linear in a, b, c, so on noise-free
// data the fit returns them to round-off, with or without an offset, over whole periods or not.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "post/sine_fit.h"

using pdamp::InputError;
using namespace pdamp::post;

TEST_CASE("sine fit: exact on a noise-free sinusoid, with and without an offset", "[post][sine_fit]") {
  const double w = 2 * M_PI * 37.0, t0 = 1.25;
  for (double offset : {0.0, 0.7, -3e-4}) {
    for (double span_periods : {1.0, 2.37, 40.0}) {
      INFO("offset " << offset << ", periods " << span_periods);
      std::vector<double> t, x;
      const double amplitude = 2e-3, phase = -1.1;  // x = a + A cos(w (t - t0) + phase)
      for (int i = 0; i < static_cast<int>(span_periods * 25); ++i) {
        t.push_back(t0 + 0.013 + i / (37.0 * 25));
        x.push_back(offset + amplitude * std::cos(w * (t.back() - t0) + phase));
      }
      const SineFit f = fit_sine(t, x, 0, t.size(), w, t0);
      CHECK(f.offset == Approx(offset).margin(1e-15));
      CHECK(f.amplitude == Approx(amplitude).epsilon(1e-11));
      CHECK(f.phase == Approx(phase).margin(1e-11));
      CHECK(f.cos_coef == Approx(amplitude * std::cos(phase)).epsilon(1e-10));
      CHECK(f.sin_coef == Approx(-amplitude * std::sin(phase)).epsilon(1e-10));
      CHECK(f.rms_residual < 1e-15);
      CHECK(f.points == t.size());
    }
  }
}

TEST_CASE("sine fit: a sub-range, and a time origin far out in a long run", "[post][sine_fit]") {
  const double w = 2 * M_PI * 100.0;
  std::vector<double> t, x;
  for (int i = 0; i < 4000; ++i) {
    t.push_back(1000.0 + i * 1e-4);                        // late in a run
    x.push_back(0.5 * std::sin(w * (t.back() - 1000.0)));  // = 0.5 cos(. - pi/2)
  }
  const SineFit f = fit_sine(t, x, 1000, 3000, w, 1000.0);
  CHECK(f.points == 2000);
  CHECK(f.amplitude == Approx(0.5).epsilon(1e-9));
  CHECK(f.phase == Approx(-M_PI / 2).margin(1e-8));
}

TEST_CASE("sine fit: too few samples, or samples that cannot resolve the sinusoid", "[post][sine_fit]") {
  std::vector<double> t{0.0, 0.1}, x{1.0, 2.0};
  CHECK_THROWS_AS(fit_sine(t, x, 0, 2, 1.0, 0.0), InputError);
  // Two samples per period, both at phase 0 mod pi: the sine column is zero.
  const double w = 2 * M_PI;
  std::vector<double> t2, x2;
  for (int i = 0; i < 10; ++i) {
    t2.push_back(0.5 * i);
    x2.push_back(i % 2 ? -1.0 : 1.0);
  }
  CHECK_THROWS_AS(fit_sine(t2, x2, 0, t2.size(), w, 0.0), InputError);
}
