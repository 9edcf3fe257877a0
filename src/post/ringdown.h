#pragma once
// Damping from a free decay by the Hilbert envelope (the paper, section 3, eq. 7-12): the envelope
// A(t) = |z(t)| of the analytic signal, in dB, falls on a straight line of slope
// -20 log10(e) zeta wn, so zeta = -slope / (20 log10(e) 2 pi fn). Sliding windows of the same fit
// give the damping against amplitude (the paper's Figure 12), which for a particle damper varies.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "post/linear_fit.h"

namespace pdamp::post {

/// 20 log10(e) 2 pi = 54.5751...: dB per second of envelope decay per unit of zeta fn (Hz). The paper's
/// eq. 12 rounds it to 54.6.
inline const double kDbDecayConstant = 20.0 * std::log10(std::exp(1.0)) * 2.0 * M_PI;

struct RingdownOptions {
  /// Periods (of the decay's frequency) dropped at each end of the transformed record: the DFT
  /// sees a record that starts and stops abruptly, and its envelope is off near either end by about
  /// 1 / (2 pi^2 d) of the amplitude at d periods from it (1 % at 5).
  double trim_periods = 5.0;
  /// Length of the sliding window for the local damping, in periods: long enough that the envelope's
  /// ripple averages out of the slope (the slope's error falls as 1 / periods^2), short enough to
  /// resolve amplitude-dependent damping.
  double window_periods = 10.0;
  double window_step_periods = 1.0;  ///< how far the window slides, in periods
  /// The fit stops where the envelope first comes within this many dB of the noise floor (at 10 dB
  /// above the floor, the floor adds 0.4 dB to the envelope).
  double floor_margin_db = 10.0;
  /// Time (time units) of the release: earlier samples are ignored. NaN: from the first sample.
  double start_time = std::numeric_limits<double>::quiet_NaN();
  /// The amplitude that is 0 dB (signal units): 1, or the value of g for an acceleration in dB re 1 g.
  double reference = 1.0;
};

/// The damping of one sliding window.
struct LocalDamping {
  double t_start = 0.0, t_end = 0.0;  ///< time units
  double amplitude = 0.0;             ///< geometric mean of the envelope over the window (signal units)
  double amplitude_db = 0.0;          ///< 20 log10(amplitude / reference) (dB)
  double zeta = 0.0;                  ///< damping ratio from the window's envelope slope (-)
  double frequency = 0.0;             ///< damped frequency from the window's phase slope (Hz)
  double r_squared = 0.0;             ///< of the window's straight-line fit
};

struct RingdownResult {
  // The analysed samples: t >= start_time, on a uniform grid.
  std::vector<double> t;            ///< time units
  std::vector<double> signal;       ///< the signal as read (signal units)
  std::vector<double> envelope;     ///< A = |z| of the signal less its offset (signal units)
  std::vector<double> envelope_db;  ///< 20 log10(A / reference) (dB)
  std::vector<double> phase;        ///< unwrapped arg z (rad)
  double offset = 0.0;     ///< the equilibrium the decay oscillates about, removed before the transform (signal units)
  bool resampled = false;  ///< the samples were off a uniform grid and were interpolated (uniform_samples.h)
  std::size_t trim_samples = 0;                 ///< samples dropped at each end (trim_periods periods)
  std::size_t valid_first = 0, valid_last = 0;  ///< [first, last): the samples left after the trim
  std::size_t fit_first = 0, fit_last = 0;      ///< [first, last): the straight-line fit's samples
  bool floor_reached = false;                   ///< the envelope levels off at a noise floor before the record ends
  double floor_db = 0.0;                        ///< that floor (dB), when reached
  LineFit fit;                                  ///< envelope_db against t: slope in dB per time unit
  double frequency = 0.0;                       ///< damped frequency fd from the slope of the phase (Hz)
  double natural_frequency = 0.0;               ///< fn = sqrt(fd^2 + (sigma / 2 pi)^2), sigma the decay rate (Hz)
  double zeta = 0.0;                            ///< -slope / (kDbDecayConstant fn) (-)
  std::vector<LocalDamping> local;              ///< the sliding windows, in time order
};

/// Analyses the free decay `x` sampled at times `t` (any spacing; see uniform_samples.h).
/// Method (docs/outputs.md, ring-down):
/// 1. keep t >= start_time; remove the offset (the equilibrium): first the mean over the last 20 %
///    of the record in whole periods, then, after a first pass of 2-5, the constant of a least-squares
///    fit of offset + decaying sinusoid (that pass's rate and frequency) to the last 20 %, and 2-5 again;
/// 2. analytic signal twice: the record zero-padded to at least twice its length (so that its end
///    does not wrap onto its start), then the record divided by the first envelope smoothed over one
///    period, transformed again and multiplied back: the second transform sees a signal of nearly
///    constant amplitude, so the edge error stays a fraction of the local amplitude instead of
///    growing with the decay's dynamic range (without it, the envelope 100 dB down a decay is
///    wrong several times over);
/// 3. trim trim_periods periods at each end;
/// 4. the fit starts at the first sample whose envelope is within 1 dB of its largest value (the
///    release, or the top of an excitation), and ends at the noise floor: when the envelope's slope
///    over the last 10 % of the trimmed record is less than a twentieth of its slope over the whole
///    and the median of that last 10 % lies at least 2 floor_margin_db below the top, that median is
///    the floor and the fit ends where the envelope first falls within floor_margin_db of it;
///    otherwise the fit runs to the trimmed end;
/// 5. zeta from the straight-line fit of dB against t, fd from the phase slope over the same span;
/// 6. the same two fits in windows of window_periods sliding by window_step_periods over the fit span.
/// Throws InputError when the record is too short (fewer than 2 trim_periods + 2 periods), sampled
/// too coarsely (fewer than 4 samples per period), or zero.
RingdownResult analyse_ringdown(const std::vector<double>& t, const std::vector<double>& x,
                                const RingdownOptions& options = {});

}  // namespace pdamp::post
