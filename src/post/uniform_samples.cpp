#include "post/uniform_samples.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/text.h"

namespace pdamp::post {
namespace {

// Natural cubic spline through (t, x): the second derivatives m at the knots (tridiagonal solve,
// Thomas algorithm; the system is diagonally dominant).
std::vector<double> spline_moments(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = t.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    const double r = (x[i + 1] - x[i]) / h1 - (x[i] - x[i - 1]) / h0;
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 1; i-- > 1;) m[i] = d[i] - c[i] * m[i + 1];
  return m;
}

}  // namespace

UniformSignal make_uniform(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = std::min(t.size(), x.size());
  if (n < 4) throw InputError("a signal needs at least 4 samples, it has " + std::to_string(n));
  std::vector<double> spacing(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    spacing[i] = t[i + 1] - t[i];
    if (!(spacing[i] > 0.0))
      throw InputError("the times do not increase at sample " + std::to_string(i + 2) +
                       " (t = " + format_real(t[i + 1]) + " after " + format_real(t[i]) + ")");
  }
  std::nth_element(spacing.begin(), spacing.begin() + static_cast<long>(spacing.size() / 2), spacing.end());
  const double h = spacing[spacing.size() / 2];

  UniformSignal out;
  out.t0 = t[0];
  out.dt = h;
  auto on_grid = [&](std::size_t i) { return std::abs(t[i] - (t[0] + h * static_cast<double>(i))) <= 1e-6 * h; };
  std::size_t regular = 0;  // samples [0, regular) are on the grid
  while (regular < n && on_grid(regular)) ++regular;
  // The run's last row (written at the end time, off the grid) is dropped rather than making the
  // whole record be interpolated.
  if (regular == n || regular == n - 1) {
    out.x.assign(x.begin(), x.begin() + static_cast<long>(regular));
    return out;
  }
  out.resampled = true;
  const std::vector<double> tt(t.begin(), t.begin() + static_cast<long>(n)),
      xx(x.begin(), x.begin() + static_cast<long>(n));
  const std::vector<double> m = spline_moments(tt, xx);
  const std::size_t count = static_cast<std::size_t>(std::floor((tt.back() - tt[0]) / h * (1.0 + 1e-12))) + 1;
  out.x.resize(count);
  std::size_t k = 0;  // knot interval [k, k+1] holding the grid time
  for (std::size_t i = 0; i < count; ++i) {
    const double s = std::min(tt[0] + h * static_cast<double>(i), tt.back());
    while (k + 2 < n && tt[k + 1] < s) ++k;
    const double hk = tt[k + 1] - tt[k], a = (tt[k + 1] - s) / hk, b = (s - tt[k]) / hk;
    out.x[i] = a * xx[k] + b * xx[k + 1] + ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * hk * hk / 6.0;
  }
  return out;
}

}  // namespace pdamp::post
