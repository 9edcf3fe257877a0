#pragma once
// The steady-state amplitude and phase of a forced structure, fitted as its run goes.
#include <cmath>

#include "support/run_deck.h"

namespace pdamp::test {

struct SineFit {
  double amplitude = 0.0;
  double phase = 0.0;  ///< the lag behind sin(w t), radians: x = amplitude sin(w t - phase)
};

/// Steps `run` to its end and fits the first structural node's z displacement as
/// x = a sin(w t) + b cos(w t) by least squares over every step (a run of whole periods):
/// amplitude hypot(a, b), phase atan2(-b, a).
inline SineFit fit_node_sine(DeckRun& run, double w) {
  double ss = 0, sc = 0, cc = 0, xs = 0, xc = 0;
  while (!run->finished()) {
    run->step();
    const double t = run->time(), x = run->structure().nodes[0].u.z();
    const double s = std::sin(w * t), co = std::cos(w * t);
    ss += s * s, sc += s * co, cc += co * co, xs += x * s, xc += x * co;
  }
  const double det = ss * cc - sc * sc;
  const double a = (xs * cc - xc * sc) / det, b = (xc * ss - xs * sc) / det;
  return {std::hypot(a, b), std::atan2(-b, a)};
}

}  // namespace pdamp::test
