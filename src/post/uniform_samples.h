#pragma once
// A signal on a uniform time grid, which the FFT behind the Hilbert transform assumes. pdamp writes
// history.csv at the first solver step at or past each multiple of DT, so its times are uniform to
// within a solver step, and exactly so when DT is a whole number of steps; a final row at the end
// time may fall off the grid.
#include <cstddef>
#include <vector>

namespace pdamp::post {

struct UniformSignal {
  double t0 = 0.0;         ///< time of the first sample (time units)
  double dt = 0.0;         ///< sample spacing (time units)
  std::vector<double> x;   ///< x[i] at t0 + i dt (signal units)
  bool resampled = false;  ///< true when the input was off the grid and has been interpolated

  double time(std::size_t i) const { return t0 + dt * static_cast<double>(i); }
};

/// `x` sampled at increasing times `t` (at least 4 samples) on a uniform grid. When every t is
/// within 1e-6 of a spacing of t[0] + i h (h the median spacing), the samples are taken as they are;
/// so they are when only the last is off the grid (the row a run adds at its end time), which is
/// dropped. Otherwise they are interpolated by a natural cubic spline onto t[0] + i h up to t.back(): its
/// error falls as (w h)^4, about 3e-5 of the amplitude at 20 samples per period, where linear
/// interpolation would flatten peaks by 1 %. Throws InputError when t does not increase.
UniformSignal make_uniform(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace pdamp::post
