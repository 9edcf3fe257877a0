#pragma once
// The frequency response of a stepped sine sweep: for each dwell, the steady-state amplitude and
// phase of a response signal at the forcing frequency, found by a least-squares sine fit over the
// settled part of the dwell.
#include <cstddef>
#include <vector>

#include "post/sweep_dwells.h"

namespace pdamp::post {

struct FrfOptions {
  /// Two block fits agree when their phasors differ by at most this fraction of the reference's
  /// magnitude (1 % of amplitude is also about 0.6 degrees of phase), or by what the response's own
  /// scatter explains (noise_factor below), whichever is larger.
  double settle_tolerance = 0.01;
  /// Standard deviations of the difference of two block means that the scatter alone explains.
  double noise_factor = 3.0;
  /// The block: max(min_settled_periods, ceil(reference_fraction periods)) whole periods; the last
  /// block of the dwell is the reference.
  int min_settled_periods = 3;
  double reference_fraction = 0.1;
};

/// Where a dwell's response has settled (see find_settled_start).
struct SettledSpan {
  std::size_t first_period = 0;  ///< the settled part is forcing periods [first_period, periods)
  std::size_t periods = 0;       ///< whole forcing periods in the dwell
  bool settled = false;          ///< false: no settled part was found; first_period = periods / 2
  double scatter = 0.0;          ///< rms of single periods' phasors about their block's, over |reference| (-)
};

/// The settled rule. The dwell [t_start, t_end) is cut into its whole forcing periods (the partial
/// period at its end is dropped) and, counting back from its end, into blocks of m periods; each
/// block is fitted on its own, the last is the reference. The scatter s is the rms of the single
/// periods' phasors about their block's over the last two blocks, relative to the reference: zero
/// for a linear structure in steady state, a few per cent for rattling particles, whose steady
/// state is stationary rather than periodic. Walking back from the reference, a block belongs to
/// the settled part while its phasor is within max(settle_tolerance, noise_factor s sqrt(2 / m)) of
/// the reference's (a transient is a trend across blocks; the scatter of a block mean is s /
/// sqrt(m)). The dwell is settled when at least the block before the reference agrees; otherwise
/// (the transient outlasts the dwell) the second half of the dwell is used and `settled` is false.
/// Throws InputError when a period holds fewer than 4 samples or the dwell fewer than m + 1 periods.
SettledSpan find_settled_start(const std::vector<double>& t, const std::vector<double>& x, const Dwell& dwell,
                               const FrfOptions& options = {});

/// One dwell's steady state.
struct FrfPoint {
  double frequency = 0.0;  ///< forcing frequency (Hz)
  double amplitude = 0.0;  ///< response amplitude (signal units)
  /// Phase of the response relative to the force (degrees, in (-180, 180]): the response is
  /// amplitude sin(force phase + phase), so a lagging response has a negative phase (a displacement
  /// of a mass-spring: 0 well below resonance, -90 at it, towards -180 above).
  double phase_deg = 0.0;
  double force_amplitude = 0.0;     ///< force units
  double receptance = 0.0;          ///< amplitude / force_amplitude (signal units per force unit)
  double offset = 0.0;              ///< the fit's constant term (signal units): a static sag, a drift
  double settled_from = 0.0;        ///< time at which the fitted part starts (time units)
  std::size_t settled_periods = 0;  ///< whole forcing periods fitted
  std::size_t dwell_periods = 0;    ///< whole forcing periods in the dwell
  bool settled = false;             ///< see SettledSpan
  double scatter = 0.0;             ///< see SettledSpan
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
