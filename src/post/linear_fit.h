#pragma once
// Least-squares straight line y = intercept + slope x (the ring-down's envelope in dB against time).
#include <cstddef>
#include <vector>

namespace pdamp::post {

struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double r_squared = 0.0;  ///< 1 - residual / total sum of squares (1 when y is constant and fitted)
  std::size_t points = 0;
};

/// Fits y[first, last) against x[first, last). Throws InputError with fewer than two points or
/// when all x are equal.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, std::size_t first, std::size_t last);

}  // namespace pdamp::post
