// post/hilbert.h: the analytic signal by FFT. A cosine holding a whole number of periods is periodic
// in the record, so the DFT's analytic signal is exact: envelope constant, phase linear, to
// round-off, for even and odd lengths alike (the Nyquist bin of an even length is the case that
// a careless weighting gets wrong).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "post/hilbert.h"

using namespace pdamp::post;

namespace {

std::vector<double> cosine(std::size_t n, double cycles, double amplitude, double phase) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amplitude * std::cos(2 * M_PI * cycles * static_cast<double>(i) / static_cast<double>(n) + phase);
  return x;
}

}  // namespace

TEST_CASE("hilbert: a whole-period cosine has a constant envelope and a linear phase", "[post][hilbert]") {
  for (std::size_t n : {512u, 1000u, 1001u, 997u, 243u}) {
    INFO("length " << n);
    const double cycles = 17, amplitude = 2.5, phase0 = 0.3;
    const std::vector<double> x = cosine(n, cycles, amplitude, phase0);
    const auto z = analytic_signal(x);
    REQUIRE(z.size() == n);
    const auto a = envelope(z);
    const auto p = unwrapped_phase(z);
    double worst_env = 0, worst_phase = 0, worst_real = 0;
    for (std::size_t i = 0; i < n; ++i) {
      worst_env = std::max(worst_env, std::abs(a[i] - amplitude));
      worst_phase = std::max(
          worst_phase, std::abs(p[i] - p[0] - 2 * M_PI * cycles * static_cast<double>(i) / static_cast<double>(n)));
      worst_real = std::max(worst_real, std::abs(z[i].real() - x[i]));
    }
    CHECK(worst_env < 1e-10 * amplitude);
    CHECK(worst_phase < 1e-10);
    CHECK(worst_real < 1e-12 * amplitude);
    CHECK(std::remainder(p[0] - phase0, 2 * M_PI) == Approx(0.0).margin(1e-12));
    // The imaginary part is the sine: H[cos] = sin.
    CHECK(z[n / 3].imag() ==
          Approx(amplitude * std::sin(2 * M_PI * cycles * static_cast<double>(n / 3) / static_cast<double>(n) + phase0))
              .margin(1e-10));
  }
}

TEST_CASE("hilbert: DC stays real, the negative frequencies are gone, the Nyquist bin is kept once",
          "[post][hilbert]") {
  // A constant is its own analytic signal.
  const auto z = analytic_signal(std::vector<double>(64, 3.0));
  for (const auto& v : z) CHECK(std::abs(v - std::complex<double>(3.0, 0.0)) < 1e-12);
  // An even length's Nyquist cosine (+1, -1, ...) is real and its own analytic signal: doubling or
  // dropping its bin would scale it by 2 or 0.
  std::vector<double> alternating(64);
  for (std::size_t i = 0; i < 64; ++i) alternating[i] = i % 2 ? -1.0 : 1.0;
  const auto za = analytic_signal(alternating);
  for (std::size_t i = 0; i < 64; ++i) CHECK(std::abs(za[i] - std::complex<double>(alternating[i], 0.0)) < 1e-12);
  // One sample.
  const auto one = analytic_signal({2.0});
  REQUIRE(one.size() == 1);
  CHECK(one[0] == std::complex<double>(2.0, 0.0));
  CHECK(analytic_signal({}).empty());
}

TEST_CASE("hilbert: the phase unwraps through many turns", "[post][hilbert]") {
  // 40 turns at 8 samples per turn: raw arg jumps by 2 pi each turn, unwrapped it climbs steadily.
  const std::size_t n = 320;
  const auto p = unwrapped_phase(analytic_signal(cosine(n, 40, 1.0, 0.0)));
  for (std::size_t i = 1; i < n; ++i) CHECK(p[i] - p[i - 1] == Approx(2 * M_PI / 8).margin(1e-9));
}

TEST_CASE("hilbert: next_smooth_length gives the next 7-smooth number", "[post][hilbert]") {
  CHECK(next_smooth_length(0) == 1);
  CHECK(next_smooth_length(1) == 1);
  CHECK(next_smooth_length(11) == 12);
  CHECK(next_smooth_length(97) == 98);
  CHECK(next_smooth_length(1024) == 1024);
  CHECK(next_smooth_length(1000003) == 1000188);  // 2^2 3^6 7^3
}
