// post/frf.h and post/sweep_dwells.h on synthetic responses: the settled rule finds where a
// transient has died away, the fit over the settled whole periods returns amplitude and phase (of
// the response relative to the force, lagging negative), and sweep.csv's dwells carry the force's
// phase from one dwell to the next.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "post/frf.h"
#include "post/sweep_dwells.h"
#include "support/temp_deck.h"

using Catch::Matchers::Contains;
using pdamp::InputError;
using pdamp::test::TempDir;
using namespace pdamp::post;

namespace {

Dwell dwell(double f, double t_start, double t_end, double force = 2.0, double phase_at_start = 0.0) {
  Dwell d;
  d.frequency = f;
  d.t_start = t_start;
  d.t_end = t_end;
  d.force_amplitude = force;
  d.phase_at_start = phase_at_start;
  return d;
}

}  // namespace

TEST_CASE("frf: the settled part starts where the transient has decayed to the tolerance", "[post][frf]") {
  // Steady X sin(force phase - lag) plus a transient B e^(-sigma s) sin(wn s) at another frequency.
  const double f = 20.0, w = 2 * M_PI * f, X = 1e-3, lag = 0.6, B = 2e-3, sigma = 8.0, wn = 2 * M_PI * 27.0;
  const double t_start = 1.0, t_end = 3.0, phase0 = 1.3;
  std::vector<double> t, x;
  for (int i = 0; i < 200 * 40 + 200; ++i) {
    const double s = i / (f * 40);  // 40 samples per forcing period, 40 periods after t_start and more
    t.push_back(t_start + s);
    x.push_back(5e-5 + X * std::sin(phase0 + w * s - lag) + B * std::exp(-sigma * s) * std::sin(wn * s));
  }
  const Dwell d = dwell(f, t_start, t_end, 2.0, phase0);
  const SettledSpan s = find_settled_start(t, x, d);
  CHECK(s.periods == 40);
  CHECK(s.settled);
  // The transient is 1 % of X at s = ln(B / (0.01 X)) / sigma = 0.66 s: period 13.2 of 40. The
  // settled part is whole blocks of 4 periods, and a block's fit projects only part of a transient
  // at another frequency onto the forcing frequency, so it passes a block or two earlier; what
  // matters, the fitted amplitude below, stays within 2e-3.
  const double expected = std::log(B / (0.01 * X)) / sigma * f;
  INFO("settled from period " << s.first_period << ", the 1 % point is at " << expected);
  CHECK(static_cast<double>(s.first_period) <= expected + 4.0);
  CHECK(static_cast<double>(s.first_period) >= expected - 8.0);
  CHECK(s.scatter < 1e-3);  // the transient's trace in single periods of the last two blocks

  const FrfPoint p = analyse_dwell(t, x, d);
  CHECK(p.settled);
  CHECK(p.settled_from == Approx(t_start + s.first_period / f).margin(1e-9));
  CHECK(p.settled_periods == 40 - s.first_period);
  CHECK(p.amplitude == Approx(X).epsilon(2e-3));
  CHECK(p.phase_deg == Approx(-lag * 180 / M_PI).margin(0.2));
  CHECK(p.receptance == Approx(X / 2.0).epsilon(2e-3));
  CHECK(p.force_amplitude == 2.0);
  CHECK(p.offset == Approx(5e-5).epsilon(0.02));
}

TEST_CASE("frf: a steady response is settled from the first period and fitted exactly", "[post][frf]") {
  const double f = 13.0, w = 2 * M_PI * f;
  std::vector<double> t, x;
  for (int i = 0; i < 1300; ++i) {  // 10 periods at 100 samples each; the dwell is 9.5 periods
    t.push_back(i / (f * 100));
    x.push_back(3.0 * std::sin(w * t.back() + 0.25));  // leads the force by 0.25 rad
  }
  const FrfPoint p = analyse_dwell(t, x, dwell(f, 0.0, 9.5 / f, -1.5));  // a negative force: half a turn more
  CHECK(p.dwell_periods == 9);
  CHECK(p.settled_from == 0.0);
  CHECK(p.amplitude == Approx(3.0).epsilon(1e-12));
  CHECK(p.phase_deg == Approx(0.25 * 180 / M_PI - 180.0).margin(1e-9));
  CHECK(p.receptance == Approx(2.0).epsilon(1e-12));
  CHECK(p.fit_residual < 1e-12);
}

TEST_CASE("frf: a response that never settles is flagged and its second half fitted", "[post][frf]") {
  const double f = 10.0, w = 2 * M_PI * f;
  std::vector<double> t, x;
  for (int i = 0; i < 2000; ++i) {
    t.push_back(i / (f * 50));
    x.push_back((1.0 + t.back()) * std::sin(w * t.back()));  // amplitude growing 25 % per second
  }
  const FrfPoint p = analyse_dwell(t, x, dwell(f, 0.0, 4.0));
  CHECK_FALSE(p.settled);
  CHECK(p.settled_periods == 20);
  CHECK(p.settled_from == Approx(2.0).margin(1e-9));
}

TEST_CASE("frf: too few samples per period or periods per dwell are refused", "[post][frf]") {
  std::vector<double> t, x;
  for (int i = 0; i < 300; ++i) {
    t.push_back(i * 0.01);
    x.push_back(std::sin(2 * M_PI * 30.0 * t.back()));
  }
  try {
    analyse_dwell(t, x, dwell(30.0, 0.0, 2.0));  // 3.3 samples per period
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("at least 4") && Contains("*DATABASE_NODOUT"));
  }
  CHECK_THROWS_AS(analyse_dwell(t, x, dwell(1.0, 0.0, 2.5)), InputError);  // 2 periods
}

TEST_CASE("frf: a sweep of dwells, its peak, and the phase carried across dwells", "[post][frf]") {
  // An exact steady state in each dwell: x = H(f) F sin(force phase + phi(f)).
  TempDir dir;
  const std::string path = dir.write("sweep.csv",
                                     "step,frequency,t_start,t_end,force_amplitude,node,dof\n"
                                     "0,10,0,0.5,2,7,3\n1,12.5,0.5,1,2,7,3\n2,15,1,1.5,2,7,3\n"
                                     "0,40,0,1,1,8,1\n1,20,1,2,1,8,1\n");
  const std::vector<StepSweep> sweeps = read_sweep_dwells(path);
  REQUIRE(sweeps.size() == 2);
  CHECK(sweeps[0].node == 7);
  CHECK(sweeps[0].dof == 3);
  REQUIRE(sweeps[0].dwells.size() == 3);
  CHECK(sweeps[0].dwells[0].phase_at_start == 0.0);
  CHECK(sweeps[0].dwells[1].phase_at_start == Approx(std::fmod(2 * M_PI * 10 * 0.5, 2 * M_PI)).margin(1e-12));
  CHECK(sweeps[0].dwells[2].phase_at_start ==
        Approx(std::fmod(2 * M_PI * (10 * 0.5 + 12.5 * 0.5), 2 * M_PI)).margin(1e-12));
  CHECK(sweeps[1].node == 8);
  CHECK(sweeps[1].dwells[1].frequency == 20.0);

  const StepSweep& s = sweeps[0];
  const double amplitude[] = {1e-3, 4e-3, 2e-3}, phase[] = {-0.2, -1.5, -2.9};
  std::vector<double> t, x;
  double force_phase = 0.0;
  for (std::size_t k = 0; k < s.dwells.size(); ++k) {
    const Dwell& d = s.dwells[k];
    for (int i = 0; i < 500; ++i) {
      const double tt = d.t_start + i * 1e-3;
      t.push_back(tt);
      x.push_back(amplitude[k] * 2.0 * std::sin(force_phase + 2 * M_PI * d.frequency * (tt - d.t_start) + phase[k]));
    }
    force_phase += 2 * M_PI * d.frequency * (d.t_end - d.t_start);
  }
  const Frf frf = analyse_frf(t, x, s);
  REQUIRE(frf.points.size() == 3);
  CHECK(frf.peak == 1);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("dwell " << k);
    CHECK(frf.points[k].amplitude == Approx(2.0 * amplitude[k]).epsilon(1e-9));
    CHECK(frf.points[k].receptance == Approx(amplitude[k]).epsilon(1e-9));
    CHECK(frf.points[k].phase_deg == Approx(phase[k] * 180 / M_PI).margin(1e-6));
  }
  // A dwell past the end of the history.
  const Dwell late = dwell(10.0, 1.5, 2.5);
  StepSweep longer = s;
  longer.dwells.push_back(late);
  CHECK_THROWS_AS(analyse_frf(t, x, longer), InputError);
}

TEST_CASE("frf: sweep.csv errors name the file and the line", "[post][frf]") {
  TempDir dir;
  auto message = [&](const std::string& body) {
    const std::string path = dir.write("s.csv", "step,frequency,t_start,t_end,force_amplitude,node,dof\n" + body);
    try {
      read_sweep_dwells(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("1,10,0,1,1,1,3\n"), Contains("s.csv:2:") && Contains("step 0"));
  CHECK_THAT(message("0,10,0,1,1,1,3\n2,10,1,2,1,1,3\n"), Contains("s.csv:3:") && Contains("step 2 follows step 0"));
  CHECK_THAT(message("0,10,1,1,1,1,3\n"), Contains("s.csv:2:") && Contains("t_end"));
  CHECK_THAT(message("0,-10,0,1,1,1,3\n"), Contains("s.csv:2:") && Contains("frequency"));
  CHECK_THAT(message("0,10,0,1,1,1,3\n1,10,1,2,1,2,3\n"), Contains("s.csv:3:") && Contains("node and dof"));
  CHECK_THAT(message(""), Contains("no dwells"));
  const std::string no_column = dir.write("n.csv", "step,frequency,t_start\n0,1,0\n");
  CHECK_THROWS_WITH(read_sweep_dwells(no_column), Contains("n.csv") && Contains("t_end"));
}

TEST_CASE("frf: a steady but irregular response (rattling particles) is settled; a trend is not", "[post][frf]") {
  // Steady X sin(force phase - lag) with a period-to-period amplitude jitter of 5 % (random, fixed
  // seed): stationary, not periodic. With the 1 % tolerance alone it would never settle.
  const double f = 25.0, w = 2 * M_PI * f, X = 1e-3, lag = 0.4;
  std::vector<double> t, x, y;
  unsigned state = 12345u;
  auto uniform = [&] {  // a small LCG: the same jitter on every machine
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0 - 0.5;
  };
  double jitter = 0.0;
  for (int i = 0; i < 100 * 40; ++i) {  // 100 periods of 40 samples
    const double s = i / (f * 40);
    if (i % 40 == 0) jitter = 0.05 * std::sqrt(12.0) * uniform();  // rms 5 %
    t.push_back(s);
    x.push_back(X * (1.0 + jitter) * std::sin(w * s - lag));
    // The same with a slow rise over the dwell (a transient): 30 % -> 0 % below X at the end.
    y.push_back(x.back() * (1.0 - 0.3 * std::exp(-s / 1.0)));
  }
  const Dwell d = dwell(f, 0.0, 4.0, 1.0, 0.0);
  const SettledSpan steady = find_settled_start(t, x, d);
  CHECK(steady.scatter == Approx(0.05).epsilon(0.3));
  CHECK(steady.settled);
  CHECK(steady.first_period <= 20);  // most of the dwell
  const FrfPoint p = analyse_dwell(t, x, d);
  CHECK(p.amplitude == Approx(X).epsilon(0.02));
  CHECK(p.phase_deg == Approx(-lag * 180 / M_PI).margin(1.0));
  // The rise is 30 % e^(-s). Blocks are 10 periods (0.4 s); a block agrees with the last within
  // 3 x 5 % x sqrt(2 / 10) = 6.7 %, so the early part (9 % short at s = 1.2 s, 30 % at the start)
  // is left out, and what a 5 % jitter cannot tell from noise is kept: the fit is then at most a
  // few per cent low (2.6 % expected), against 10 % over the whole dwell.
  const SettledSpan rising = find_settled_start(t, y, d);
  CHECK(rising.first_period >= 30);
  const FrfPoint q = analyse_dwell(t, y, d);
  CHECK(q.amplitude == Approx(X).epsilon(0.04));
}
