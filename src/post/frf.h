#pragma once
// The frequency response of a stepped sine sweep: for each dwell, the steady-state amplitude and
// phase of a response signal at the forcing frequency, found by a least-squares sine fit over the
// settled part of the dwell.
#include <cstddef>
#include <vector>

#include "post/sweep_dwells.h"

namespace pdamp::post {

struct FrfOptions {
  /// A forcing period is settled when its own fitted phasor (a + b cos + c sin over that one period)
  /// is within this fraction of the reference phasor's magnitude (1 % of amplitude is also about
  /// 0.6 degrees of phase).
  double settle_tolerance = 0.01;
  /// The reference: the fit over the last max(min_settled_periods, ceil(reference_fraction
  /// periods)) periods of the dwell, which is also the shortest settled part accepted.
  int min_settled_periods = 3;
  double reference_fraction = 0.1;
};

/// Where a dwell's response has settled (see find_settled_start).
struct SettledSpan {
  std::size_t first_period = 0;  ///< the settled part is forcing periods [first_period, periods)
  std::size_t periods = 0;       ///< whole forcing periods in the dwell
  bool settled = false;          ///< false: no settled part was found; first_period = periods / 2
};

/// The settled rule. The dwell [t_start, t_end) is cut into its whole forcing periods (the partial
/// period at its end is dropped); each period's samples are fitted on their own. Walking back from
/// the last period, the settled part extends while each period's phasor stays within
/// settle_tolerance of the reference's; it must hold at least the reference's periods. When it
/// does not (the transient outlasts the dwell, or a rattling particle response never repeats), the
/// second half of the dwell is used and `settled` is false. Throws InputError when a period holds
/// fewer than 4 samples or the dwell fewer than the reference's periods + 1.
SettledSpan find_settled_start(const std::vector<double>& t, const std::vector<double>& x, const Dwell& dwell,
                               const FrfOptions& options = {});

/// One dwell's steady state.
struct FrfPoint {
  double frequency = 0.0;        ///< forcing frequency (Hz)
  double amplitude = 0.0;        ///< response amplitude (signal units)
  /// Phase of the response relative to the force (degrees, in (-180, 180]): the response is
  /// amplitude sin(force phase + phase), so a lagging response has a negative phase (a displacement
  /// of a mass-spring: 0 well below resonance, -90 at it, towards -180 above).
  double phase_deg = 0.0;
  double force_amplitude = 0.0;  ///< force units
  double receptance = 0.0;       ///< amplitude / force_amplitude (signal units per force unit)
  double offset = 0.0;           ///< the fit's constant term (signal units): a static sag, a drift
  double settled_from = 0.0;     ///< time at which the fitted part starts (time units)
  std::size_t settled_periods = 0;  ///< whole forcing periods fitted
  std::size_t dwell_periods = 0;    ///< whole forcing periods in the dwell
  bool settled = false;             ///< see SettledSpan
  double fit_residual = 0.0;        ///< rms of response - fit over the fitted part, over amplitude (-)
};

/// The steady state of one dwell: find_settled_start, then the sine fit over the settled periods.
FrfPoint analyse_dwell(const std::vector<double>& t, const std::vector<double>& x, const Dwell& dwell,
                       const FrfOptions& options = {});

struct Frf {
  std::vector<FrfPoint> points;  ///< in the sweep's playing order
  std::size_t peak = 0;          ///< index of the largest amplitude
};

/// Every dwell of `sweep` against the response x(t) (history times; any spacing).
Frf analyse_frf(const std::vector<double>& t, const std::vector<double>& x, const StepSweep& sweep,
                const FrfOptions& options = {});

}  // namespace pdamp::post
