// post/uniform_samples.h: history times onto the uniform grid the FFT needs.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "post/uniform_samples.h"

using pdamp::InputError;
using namespace pdamp::post;

TEST_CASE("uniform samples: a uniform record is taken as it is, a final off-grid row dropped", "[post][uniform]") {
  std::vector<double> t, x;
  for (int i = 0; i < 100; ++i) {
    t.push_back(0.5 + i * 1e-3);
    x.push_back(i);
  }
  UniformSignal u = make_uniform(t, x);
  CHECK_FALSE(u.resampled);
  CHECK(u.x == x);
  CHECK(u.dt == Approx(1e-3).epsilon(1e-12));
  CHECK(u.t0 == 0.5);
  t.push_back(t.back() + 0.4e-3);  // the run's end, half a spacing on
  x.push_back(-1.0);
  u = make_uniform(t, x);
  CHECK_FALSE(u.resampled);
  CHECK(u.x.size() == 100);
}

TEST_CASE("uniform samples: jittered times are interpolated by a cubic spline", "[post][uniform]") {
  // 20 samples per period, each time off its grid point by up to 30 % of a spacing.
  const double w = 2 * M_PI * 10.0, h = 1.0 / 200.0;
  std::vector<double> t, x;
  for (int i = 0; i < 400; ++i) {
    t.push_back(i * h + (i % 3 == 1 ? 0.3 * h : i % 3 == 2 ? -0.2 * h : 0.0));
    x.push_back(std::sin(w * t.back()));
  }
  const UniformSignal u = make_uniform(t, x);
  CHECK(u.resampled);
  double worst = 0.0;
  for (std::size_t i = 5; i + 5 < u.x.size(); ++i) worst = std::max(worst, std::abs(u.x[i] - std::sin(w * u.time(i))));
  INFO("largest interpolation error " << worst);
  CHECK(worst < 1e-3);  // (w h)^4 / 384-ish, far below linear interpolation's (w h)^2 / 8 = 1.2e-2
}

TEST_CASE("uniform samples: times must increase", "[post][uniform]") {
  CHECK_THROWS_AS(make_uniform({0, 1, 1, 2, 3}, {0, 0, 0, 0, 0}), InputError);
  CHECK_THROWS_AS(make_uniform({0, 1, 2}, {0, 0, 0}), InputError);
}
