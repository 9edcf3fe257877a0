#pragma once
// Curve::value's own arithmetic, for expected values that must match it to the last bit.
namespace pdamp::test {

/// Linear between (x0, y0) and (x1, y1) at x, scaled by sfo, in the order of operations of
/// Curve::value (so that the result is bit-identical, not merely close).
inline double between(double x, double x0, double y0, double x1, double y1, double sfo = 1.0) {
  const double w = (x - x0) / (x1 - x0);
  return sfo * (y0 + w * (y1 - y0) + 0.0);
}

}  // namespace pdamp::test
