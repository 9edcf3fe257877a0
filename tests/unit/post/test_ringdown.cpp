// post/ringdown.h on synthetic decays x = A e^(-zeta wn t) cos(wd t): zeta and the damped frequency
// come back (to far better than the 1 % of verification.md item 11), with an offset, a noise floor,
// a late release and an acceleration in dB re 1 g; amplitude-dependent damping shows in the windows.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "core/error.h"
#include "post/ringdown.h"

using pdamp::InputError;
using namespace pdamp::post;

namespace {

struct Decay {
  std::vector<double> t, x;
};

// zeta, fn (Hz), duration, samples per period; x(0) = A at rest (cos + zeta/sqrt(1-zeta^2) sin).
Decay decay(double zeta, double fn, double duration, double samples_per_period, double amplitude = 1.0,
            double offset = 0.0, double noise = 0.0) {
  const double wn = 2 * M_PI * fn, wd = wn * std::sqrt(1 - zeta * zeta), h = 1.0 / (fn * samples_per_period);
  std::mt19937 random(12345);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Decay d;
  for (int i = 0; i * h <= duration; ++i) {
    const double t = i * h;
    d.t.push_back(t);
    d.x.push_back(offset +
                  amplitude * std::exp(-zeta * wn * t) *
                      (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)) +
                  noise * gauss(random));
  }
  return d;
}

}  // namespace

TEST_CASE("ringdown: the dB constant is 20 log10(e) 2 pi = 54.575", "[post][ringdown]") {
  CHECK(kDbDecayConstant == Approx(54.5751).margin(1e-4));
}

TEST_CASE("ringdown: a linear decay gives back zeta and the damped frequency", "[post][ringdown]") {
  for (double zeta : {0.001, 0.002, 0.01, 0.05}) {
    for (double spp : {8.0, 40.0}) {
      const double fn = 31.8;
      const double duration = std::min(3.0, 80.0 / (zeta * 2 * M_PI * fn * 8.686) + 0.5);  // up to 80 dB of decay
      const Decay d = decay(zeta, fn, duration, spp);
      const RingdownResult r = analyse_ringdown(d.t, d.x);
      const double fd = fn * std::sqrt(1 - zeta * zeta);
      INFO("zeta " << zeta << ", samples per period " << spp << ": zeta " << r.zeta << ", fd " << r.frequency);
      CHECK(r.zeta == Approx(zeta).epsilon(1e-3));  // 54.6 instead of 54.575 is 4.6e-4 off, well inside: see below
      CHECK(r.frequency == Approx(fd).epsilon(1e-5));
      CHECK(r.natural_frequency == Approx(fn).epsilon(1e-5));
      CHECK_FALSE(r.floor_reached);
      CHECK(r.fit.r_squared > 0.999);
      // The trim: 5 periods each end.
      CHECK(r.t[r.valid_first] - r.t.front() == Approx(5.0 / fd).margin(1.0 / (fd * spp)));
      CHECK(r.t.back() - r.t[r.valid_last - 1] == Approx(5.0 / fd).margin(2.0 / (fd * spp)));
      // Every window of a linear decay has the same damping.
      REQUIRE_FALSE(r.local.empty());
      for (const LocalDamping& w : r.local) CHECK(w.zeta == Approx(zeta).epsilon(0.02));
    }
  }
}

TEST_CASE("ringdown: tight enough to tell 54.575 from the paper's rounded 54.6", "[post][ringdown]") {
  const Decay d = decay(0.01, 25.0, 2.0, 32);
  const RingdownResult r = analyse_ringdown(d.t, d.x);
  const double paper = -r.fit.slope / (54.6 * r.natural_frequency);
  INFO("zeta " << r.zeta << " (error " << r.zeta / 0.01 - 1 << "); with 54.6: " << paper);
  CHECK(std::abs(r.zeta / 0.01 - 1) < 1e-4);
  CHECK(std::abs(paper / 0.01 - 1) > 3e-4);
}

TEST_CASE("ringdown: an offset (a static sag) is removed", "[post][ringdown]") {
  const Decay d = decay(0.01, 20.0, 2.0, 25, 1e-3, 4e-4);
  const RingdownResult r = analyse_ringdown(d.t, d.x);
  CHECK(r.offset == Approx(4e-4).epsilon(1e-6));
  CHECK(r.zeta == Approx(0.01).epsilon(1e-3));
  for (const LocalDamping& w : r.local) CHECK(w.zeta == Approx(0.01).epsilon(0.02));
}

TEST_CASE("ringdown: the fit stops at the noise floor", "[post][ringdown]") {
  // 1 m decaying at zeta 0.02, 50 Hz: 60 dB down by 1.1 s; noise of rms 1e-4 (-80 dB) from the start.
  const Decay d = decay(0.02, 50.0, 3.0, 20, 1.0, 0.0, 1e-4);
  const RingdownResult r = analyse_ringdown(d.t, d.x);
  INFO("floor " << r.floor_db << " dB, fit to t = " << r.t[r.fit_last - 1] << ", zeta " << r.zeta);
  CHECK(r.floor_reached);
  CHECK(r.floor_db == Approx(-80.0).margin(6.0));
  // The first sample within 10 dB of the floor: the noise moves the envelope by a few dB there.
  CHECK(r.envelope_db[r.fit_last - 1] == Approx(r.floor_db + 10.0).margin(5.0));
  CHECK(r.zeta == Approx(0.02).epsilon(0.01));
}

TEST_CASE("ringdown: a late release (--t0) and an acceleration in dB re 1 g", "[post][ringdown]") {
  Decay d = decay(0.005, 40.0, 2.0, 30, 2.0 * 9.81);  // 2 g peak
  for (double& t : d.t) t += 0.3;
  // Before the release: the structure held still at its displaced position.
  Decay held;
  for (int i = 0; i < 300; ++i) {
    held.t.push_back(i * 1e-3);
    held.x.push_back(2.0 * 9.81);
  }
  held.t.insert(held.t.end(), d.t.begin(), d.t.end());
  held.x.insert(held.x.end(), d.x.begin(), d.x.end());
  RingdownOptions options;
  options.start_time = 0.3;
  options.reference = 9.81;
  const RingdownResult r = analyse_ringdown(held.t, held.x, options);
  CHECK(r.t.front() == Approx(0.3));
  CHECK(r.zeta == Approx(0.005).epsilon(1e-3));
  // The first window's amplitude: 2 g decayed over the trim and half a window (10 periods).
  const double fd = 40.0 * std::sqrt(1 - 0.005 * 0.005);
  const double centre = 0.5 * (r.local.front().t_start + r.local.front().t_end) - 0.3;
  const double expected = 2.0 * std::exp(-0.005 * 2 * M_PI * 40.0 * centre);
  CHECK(r.local.front().amplitude_db == Approx(20 * std::log10(expected)).margin(0.01));
  CHECK(r.local.front().amplitude == Approx(expected * 9.81).epsilon(1e-3));
  CHECK(r.local.front().t_start == Approx(0.3 + 5.0 / fd).margin(1e-3));
}

TEST_CASE("ringdown: damping that changes with amplitude shows in the windows", "[post][ringdown]") {
  // zeta 0.02 until the amplitude is 20 dB down (t1), zeta 0.004 after: a particle damper's kind of
  // decay (the paper's Figure 12). Phase continuous, envelope continuous at t1.
  const double fn = 30.0, wn = 2 * M_PI * fn, z1 = 0.02, z2 = 0.004, t1 = std::log(10.0) / (z1 * wn);
  std::vector<double> t, x;
  for (int i = 0; i * (1.0 / (fn * 25)) <= t1 + 1.5; ++i) {
    const double s = i / (fn * 25);
    const double env = s < t1 ? std::exp(-z1 * wn * s) : 0.1 * std::exp(-z2 * wn * (s - t1));
    t.push_back(s);
    x.push_back(env * std::cos(wn * s));
  }
  const RingdownResult r = analyse_ringdown(t, x);
  REQUIRE(r.local.size() > 20);
  std::size_t high = 0, low = 0;
  for (const LocalDamping& w : r.local) {
    if (w.t_end < t1 - 0.01) {
      CHECK(w.zeta == Approx(z1).epsilon(0.03));
      CHECK(w.amplitude_db > -20.5);
      ++high;
    }
    if (w.t_start > t1 + 0.01) {
      CHECK(w.zeta == Approx(z2).epsilon(0.03));
      CHECK(w.amplitude_db < -19.5);
      ++low;
    }
  }
  CHECK(high > 3);
  CHECK(low > 3);
}

TEST_CASE("ringdown: records too short, too coarse or flat are refused", "[post][ringdown]") {
  Decay d = decay(0.01, 30.0, 0.3, 20);  // 9 periods: 5 trimmed each end leaves none
  CHECK_THROWS_AS(analyse_ringdown(d.t, d.x), InputError);
  d = decay(0.01, 30.0, 2.0, 3);  // 3 samples per period
  CHECK_THROWS_AS(analyse_ringdown(d.t, d.x), InputError);
  std::vector<double> t(500), x(500, 1.0);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = i * 1e-3;
  CHECK_THROWS_AS(analyse_ringdown(t, x), InputError);
  RingdownOptions late;
  late.start_time = 10.0;
  d = decay(0.01, 30.0, 2.0, 20);
  CHECK_THROWS_AS(analyse_ringdown(d.t, d.x, late), InputError);
}
