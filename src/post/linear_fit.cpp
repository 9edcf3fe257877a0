#include "post/linear_fit.h"

#include "core/error.h"

namespace pdamp::post {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, std::size_t first, std::size_t last) {
  if (last > x.size() || last > y.size() || last < first + 2)
    throw InputError("straight-line fit: needs at least two points");
  const double n = static_cast<double>(last - first);
  // Centred sums: no cancellation when x is a late time span (t ~ 1e2, spacing ~ 1e-5).
  double mx = 0.0, my = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) throw InputError("straight-line fit: all abscissae are equal");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  const double residual = syy - fit.slope * sxy;
  fit.r_squared = syy > 0.0 ? 1.0 - residual / syy : 1.0;
  fit.points = last - first;
  return fit;
}

}  // namespace pdamp::post
