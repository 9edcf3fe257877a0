#include "post/ringdown.h"

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "post/hilbert.h"
#include "post/uniform_samples.h"

namespace pdamp::post {
namespace {

// The analytic signal of x zero-padded to a fast length of at least twice its own: the DFT's
// periodic wrap then joins x's end to zeros rather than to its (large) start.
std::vector<std::complex<double>> padded_analytic_signal(const std::vector<double>& x) {
  std::vector<double> padded(x);
  padded.resize(next_smooth_length(2 * x.size()), 0.0);
  std::vector<std::complex<double>> z = analytic_signal(padded);
  z.resize(x.size());
  return z;
}

// Frequency (Hz) from the slope of the unwrapped phase over [first, last).
double phase_frequency(const std::vector<double>& t, const std::vector<double>& phase, std::size_t first,
                       std::size_t last) {
  return fit_line(t, phase, first, last).slope / (2.0 * M_PI);
}

// exp of the running mean of log(e) over `width` samples centred on each sample (the window slides
// inside the record at its ends): the envelope with its once-per-period ripple averaged out.
std::vector<double> smoothed_envelope(const std::vector<double>& e, std::size_t width) {
  const std::size_t n = e.size();
  width = std::clamp<std::size_t>(width, 1, n);
  double largest = 0.0;
  for (double v : e) largest = std::max(largest, v);
  const double tiny = std::max(largest * 1e-300, std::numeric_limits<double>::min());  // no log(0) where x is exactly 0
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + std::log(std::max(e[i], tiny));
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = std::min(i >= width / 2 ? i - width / 2 : 0, n - width);
    s[i] = std::exp((prefix[first + width] - prefix[first]) / static_cast<double>(width));
  }
  return s;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// zeta from an envelope slope (dB per time unit) and a damped frequency (Hz): sigma = zeta wn,
// wd = wn sqrt(1 - zeta^2), so zeta = sigma / sqrt(sigma^2 + wd^2), i.e. the slope over
// kDbDecayConstant times the natural frequency.
double zeta_of(double slope_db, double damped_hz, double& natural_hz) {
  const double sigma = -slope_db / (20.0 * std::log10(std::exp(1.0)));
  natural_hz = std::hypot(damped_hz, sigma / (2.0 * M_PI));
  return -slope_db / (kDbDecayConstant * natural_hz);
}

// 2. The analytic signal in two passes (ringdown.h): fills r.envelope, r.envelope_db, r.phase for
// the signal less `offset`.
void transform(RingdownResult& r, double offset, double samples_per_period, double reference) {
  const std::size_t n = r.signal.size();
  std::vector<double> centred(n);
  for (std::size_t i = 0; i < n; ++i) centred[i] = r.signal[i] - offset;
  const std::vector<double> first_envelope = envelope(padded_analytic_signal(centred));
  const std::vector<double> smooth =
      smoothed_envelope(first_envelope, static_cast<std::size_t>(std::llround(samples_per_period)) | 1u);
  for (std::size_t i = 0; i < n; ++i) centred[i] /= smooth[i];
  const std::vector<std::complex<double>> z = padded_analytic_signal(centred);
  r.envelope = envelope(z);
  for (std::size_t i = 0; i < n; ++i) r.envelope[i] *= smooth[i];
  r.phase = unwrapped_phase(z);
  r.envelope_db.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.envelope_db[i] = 20.0 * std::log10(std::max(r.envelope[i], 1e-300) / reference);
}

// 3.-5. The trim, the fit's span and the whole decay's fit, from r's envelope and phase.
void fit_decay(RingdownResult& r, const RingdownOptions& options, double dt) {
  const std::size_t n = r.t.size();
  const double hz = phase_frequency(r.t, r.phase, n / 10, n - n / 10);  // over the middle of the record
  r.trim_samples = static_cast<std::size_t>(std::ceil(options.trim_periods / (hz * dt)));
  const std::size_t two_periods = static_cast<std::size_t>(std::ceil(2.0 / (hz * dt)));
  if (n < 2 * r.trim_samples + two_periods)
    throw InputError("ring-down: after trimming " + format_significant(options.trim_periods, 3) +
                     " periods at each end, less than 2 periods are left (a longer run?)");
  r.valid_first = r.trim_samples;
  r.valid_last = n - r.trim_samples;

  double top = -HUGE_VAL;
  for (std::size_t i = r.valid_first; i < r.valid_last; ++i) top = std::max(top, r.envelope_db[i]);
  r.fit_first = r.valid_first;
  while (r.envelope_db[r.fit_first] < top - 1.0) ++r.fit_first;
  r.fit_last = r.valid_last;
  if (r.fit_last < r.fit_first + two_periods)
    throw InputError("ring-down: the envelope peaks less than 2 periods before the end of the trimmed record");
  const std::size_t tail = std::max<std::size_t>((r.fit_last - r.fit_first) / 10, 3);
  const LineFit whole = fit_line(r.t, r.envelope_db, r.fit_first, r.fit_last);
  const LineFit end = fit_line(r.t, r.envelope_db, r.fit_last - tail, r.fit_last);
  // A twentieth: a particle damper's tail, where the particles have stopped and only the
  // structure's own damping is left, decays at a tenth of the average rate or so; it is a decay,
  // not a floor.
  // And a floor lies far below the top (twice the margin): a record that decays by a few dB only,
  // with a flat stretch at its end, has not reached one.
  const double tail_db = median(std::vector<double>(r.envelope_db.begin() + static_cast<long>(r.fit_last - tail),
                                                    r.envelope_db.begin() + static_cast<long>(r.fit_last)));
  r.floor_reached =
      whole.slope < 0.0 && end.slope > 0.05 * whole.slope && top - tail_db >= 2.0 * options.floor_margin_db;
  r.floor_db = 0.0;
  if (r.floor_reached) {
    r.floor_db = tail_db;
    std::size_t stop = r.fit_first;
    while (stop < r.fit_last && r.envelope_db[stop] > r.floor_db + options.floor_margin_db) ++stop;
    if (stop < r.fit_first + two_periods)
      throw InputError("ring-down: the envelope starts within " + format_significant(options.floor_margin_db, 3) +
                       " dB of its noise floor (" + format_significant(r.floor_db, 4) + " dB): no decay to fit");
    r.fit_last = stop;
  }
  r.fit = fit_line(r.t, r.envelope_db, r.fit_first, r.fit_last);
  r.frequency = phase_frequency(r.t, r.phase, r.fit_first, r.fit_last);
  r.zeta = zeta_of(r.fit.slope, r.frequency, r.natural_frequency);
}

// The offset by least squares over the last 20 % of the record: x ~ offset + e^(-sigma s)
// (b cos wd s + c sin wd s), s the time from the tail's start, with the decay rate and frequency of
// a first fit. A plain mean would carry about zeta of the tail's amplitude (a decaying cosine does
// not average to zero over its periods), which ripples the envelope there by as much.
double fitted_offset(const RingdownResult& r) {
  const std::size_t n = r.t.size();
  const std::size_t first = n - std::max<std::size_t>(n / 5, 4);
  const double sigma = -r.fit.slope / (20.0 * std::log10(std::exp(1.0)));
  const double wd = 2.0 * M_PI * r.frequency;
  Eigen::MatrixXd design(static_cast<Eigen::Index>(n - first), 3);
  Eigen::VectorXd rhs(design.rows());
  for (std::size_t i = first; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i - first);
    const double s = r.t[i] - r.t[first], decay = std::exp(-sigma * s);
    design(row, 0) = 1.0;
    design(row, 1) = decay * std::cos(wd * s);
    design(row, 2) = decay * std::sin(wd * s);
    rhs(row) = r.signal[i];
  }
  return design.colPivHouseholderQr().solve(rhs)(0);
}

}  // namespace

RingdownResult analyse_ringdown(const std::vector<double>& t_in, const std::vector<double>& x_in,
                                const RingdownOptions& options) {
  if (!(options.trim_periods >= 0.0) || !(options.window_periods > 0.0) || !(options.window_step_periods > 0.0) ||
      !(options.reference > 0.0) || !(options.floor_margin_db >= 0.0))
    throw InputError("ring-down: the trim, window, step, floor margin and reference must be positive");
  // 1. The samples from the release on, on a uniform grid.
  std::vector<double> t, x;
  for (std::size_t i = 0; i < std::min(t_in.size(), x_in.size()); ++i)
    if (std::isnan(options.start_time) || t_in[i] >= options.start_time) {
      t.push_back(t_in[i]);
      x.push_back(x_in[i]);
    }
  if (t.size() < 4)
    throw InputError(
        "ring-down: " + std::to_string(t.size()) + " samples from t = " +
        format_real(std::isnan(options.start_time) ? (t_in.empty() ? 0.0 : t_in.front()) : options.start_time) +
        " on; a decay needs many more");
  const UniformSignal uniform = make_uniform(t, x);
  RingdownResult r;
  r.resampled = uniform.resampled;
  r.signal = uniform.x;
  const std::size_t n = r.signal.size();
  r.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.t[i] = uniform.time(i);
  const double dt = uniform.dt;

  // A first look for the frequency, about the plain mean.
  double mean = 0.0;
  for (double v : r.signal) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> centred(n);
  for (std::size_t i = 0; i < n; ++i) centred[i] = r.signal[i] - mean;
  const std::vector<std::complex<double>> z = padded_analytic_signal(centred);
  double peak = 0.0;
  for (const auto& v : z) peak = std::max(peak, std::abs(v));
  if (!(peak > 0.0)) throw InputError("ring-down: the signal is constant: there is no decay to analyse");
  const double rough_hz = phase_frequency(r.t, unwrapped_phase(z), n / 10, n - n / 10);  // the middle 80 %
  const double samples_per_period = 1.0 / (rough_hz * dt);
  if (!(rough_hz > 0.0) || samples_per_period < 4.0)
    throw InputError("ring-down: the signal is sampled " + format_significant(samples_per_period, 3) +
                     " times per period; at least 4 are needed (make *DATABASE_NODOUT DT smaller)");
  const double periods = static_cast<double>(n - 1) * dt * rough_hz;
  if (periods < 2.0 * options.trim_periods + 2.0)
    throw InputError("ring-down: the record holds " + format_significant(periods, 3) + " periods; the analysis trims " +
                     format_significant(options.trim_periods, 3) + " at each end and needs 2 more (a longer run?)");

  // A first offset: the mean over the last 20 % of the record in whole periods (a static sag under
  // gravity, say); a first fit with it; then the offset fitted to the decay's own shape, and the
  // analysis again.
  {
    const double whole = std::max(1.0, std::floor(0.2 * periods));
    const std::size_t count = std::min(n, static_cast<std::size_t>(std::llround(whole * samples_per_period)));
    double sum = 0.0;
    for (std::size_t i = n - count; i < n; ++i) sum += r.signal[i];
    r.offset = sum / static_cast<double>(count);
  }
  transform(r, r.offset, samples_per_period, options.reference);
  fit_decay(r, options, dt);
  r.offset = fitted_offset(r);
  transform(r, r.offset, samples_per_period, options.reference);
  fit_decay(r, options, dt);

  // 6. Sliding windows over the fit's span.
  const double period_samples = 1.0 / (r.frequency * dt);
  const std::size_t width =
      std::max<std::size_t>(static_cast<std::size_t>(std::llround(options.window_periods * period_samples)), 3);
  const std::size_t step =
      std::max<std::size_t>(static_cast<std::size_t>(std::llround(options.window_step_periods * period_samples)), 1);
  for (std::size_t first = r.fit_first; first + width <= r.fit_last; first += step) {
    const std::size_t last = first + width;
    const LineFit f = fit_line(r.t, r.envelope_db, first, last);
    LocalDamping w;
    w.t_start = r.t[first];
    w.t_end = r.t[last - 1];
    w.frequency = phase_frequency(r.t, r.phase, first, last);
    double natural = 0.0;
    w.zeta = zeta_of(f.slope, w.frequency, natural);
    w.amplitude_db = f.intercept + f.slope * 0.5 * (w.t_start + w.t_end);  // the mean dB over the window
    w.amplitude = options.reference * std::pow(10.0, w.amplitude_db / 20.0);
    w.r_squared = f.r_squared;
    r.local.push_back(w);
  }
  return r;
}

}  // namespace pdamp::post
