#pragma once
// Least-squares fit of a sinusoid of known frequency: x(t) ~ a + b cos(w (t - t0)) + c sin(w (t - t0)).
// Linear in a, b, c, so it is exact for a noise-free sinusoid and needs no starting guess; the FRF
// fits each dwell's steady state with it.
#include <cstddef>
#include <vector>

namespace pdamp::post {

struct SineFit {
  double offset = 0.0;     ///< a (signal units)
  double cos_coef = 0.0;   ///< b (signal units)
  double sin_coef = 0.0;   ///< c (signal units)
  double amplitude = 0.0;  ///< sqrt(b^2 + c^2) (signal units)
  /// rad, in (-pi, pi]: the fit is a + amplitude cos(w (t - t0) + phase), i.e. phase = atan2(-c, b).
  double phase = 0.0;
  double rms_residual = 0.0;  ///< root mean square of x - fit over the points (signal units)
  std::size_t points = 0;
};

/// Fits x[first, last) against t[first, last) at angular frequency `omega` (rad per time unit),
/// with `t0` (time units) the time origin of the cosine and sine (take one inside the span: it keeps
/// w (t - t0) small, so the fit does not lose digits late in a long run). Throws InputError with
/// fewer than three points or when the three columns are (nearly) dependent, e.g. samples that all
/// fall on the same phase.
SineFit fit_sine(const std::vector<double>& t, const std::vector<double>& x, std::size_t first, std::size_t last,
                 double omega, double t0);

}  // namespace pdamp::post
