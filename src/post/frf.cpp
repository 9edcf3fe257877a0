#include "post/frf.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "post/sine_fit.h"

namespace pdamp::post {
namespace {

std::string describe(const Dwell& d) {
  return "dwell " + std::to_string(d.step) + " (" + format_significant(d.frequency, 6) + " Hz)";
}

// Index of the first sample at or after time `at` in sorted t.
std::size_t first_at(const std::vector<double>& t, double at) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), at) - t.begin());
}

struct Periods {
  std::vector<std::size_t> starts;  // sample index where each whole period starts; one more at the end
  double omega = 0.0;
};

// The dwell's whole forcing periods: period j holds the samples with
// t_start + j T <= t < t_start + (j + 1) T.
Periods whole_periods(const std::vector<double>& t, const Dwell& d) {
  Periods p;
  p.omega = 2.0 * M_PI * d.frequency;
  const double period = 1.0 / d.frequency;
  // A small allowance: a dwell that holds exactly N periods must not lose the last to round-off.
  const auto count = static_cast<std::size_t>(std::floor((d.t_end - d.t_start) * d.frequency * (1.0 + 1e-12) + 1e-9));
  for (std::size_t j = 0; j <= count; ++j)  // never past t_end, where the next dwell's force begins
    p.starts.push_back(first_at(t, std::min(d.t_start + static_cast<double>(j) * period, d.t_end)));
  return p;
}

std::complex<double> phasor(const SineFit& f) { return {f.cos_coef, f.sin_coef}; }

}  // namespace

SettledSpan find_settled_start(const std::vector<double>& t, const std::vector<double>& x, const Dwell& d,
                               const FrfOptions& options) {
  const Periods p = whole_periods(t, d);
  SettledSpan s;
  s.periods = p.starts.size() - 1;
  const std::size_t reference = std::max<std::size_t>(
      static_cast<std::size_t>(std::max(1, options.min_settled_periods)),
      static_cast<std::size_t>(std::ceil(options.reference_fraction * static_cast<double>(s.periods))));
  if (s.periods < reference + 1)
    throw InputError(describe(d) + ": the dwell holds " + std::to_string(s.periods) +
                     " whole forcing periods; at least " + std::to_string(reference + 1) +
                     " are needed (a longer DWELL?)");
  for (std::size_t j = 0; j < s.periods; ++j)
    if (p.starts[j + 1] < p.starts[j] + 4)
      throw InputError(describe(d) + ": history.csv has " + std::to_string(p.starts[j + 1] - p.starts[j]) +
                       " samples in a forcing period; at least 4 are needed (make *DATABASE_NODOUT DT at most " +
                       format_significant(0.25 / d.frequency, 3) + ")");
  // Blocks of `reference` periods counted back from the end of the dwell; the last is the reference.
  const std::size_t m = reference;
  const std::size_t blocks = s.periods / m;
  auto block_fit = [&](std::size_t k) {  // block k: periods [periods - (k + 1) m, periods - k m)
    return phasor(fit_sine(t, x, p.starts[s.periods - (k + 1) * m], p.starts[s.periods - k * m], p.omega, d.t_start));
  };
  const std::complex<double> ref = block_fit(0);
  // The steady response's own period-to-period scatter (zero for a linear structure, a few per cent
  // for rattling particles): each period's phasor about its block's, over the last two blocks.
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(blocks, 2); ++k) {
    const std::complex<double> mean = k == 0 ? ref : block_fit(k);
    for (std::size_t j = s.periods - (k + 1) * m; j < s.periods - k * m; ++j) {
      sum += std::norm(phasor(fit_sine(t, x, p.starts[j], p.starts[j + 1], p.omega, d.t_start)) - mean);
      ++count;
    }
  }
  s.scatter = std::abs(ref) > 0.0 ? std::sqrt(sum / static_cast<double>(count)) / std::abs(ref) : 0.0;
  // A block agrees with the reference when their difference is within the tolerance or within what
  // the scatter alone makes of a block mean (noise_factor standard deviations of it).
  const double allowed =
      std::abs(ref) *
      std::max(options.settle_tolerance, options.noise_factor * s.scatter * std::sqrt(2.0 / static_cast<double>(m)));
  std::size_t agreeing = 0;
  while (agreeing + 1 < blocks && std::abs(block_fit(agreeing + 1) - ref) <= allowed) ++agreeing;
  s.settled = agreeing >= 1;
  s.first_period = s.settled ? s.periods - (agreeing + 1) * m : s.periods / 2;
  return s;
}

FrfPoint analyse_dwell(const std::vector<double>& t, const std::vector<double>& x, const Dwell& d,
                       const FrfOptions& options) {
  const SettledSpan s = find_settled_start(t, x, d, options);
  const Periods p = whole_periods(t, d);
  const SineFit f = fit_sine(t, x, p.starts[s.first_period], p.starts[s.periods], p.omega, d.t_start);
  FrfPoint r;
  r.frequency = d.frequency;
  r.amplitude = f.amplitude;
  r.force_amplitude = d.force_amplitude;
  r.receptance = d.force_amplitude != 0.0 ? f.amplitude / std::abs(d.force_amplitude) : 0.0;
  // The response is offset + A cos(w (t - t_start) + fit phase); the force is
  // F sin(phase_at_start + w (t - t_start)) = F cos(w (t - t_start) + phase_at_start - pi/2).
  // A negative F is the same sine turned over: half a turn more.
  double relative = f.phase - (d.phase_at_start - 0.5 * M_PI) - (d.force_amplitude < 0.0 ? M_PI : 0.0);
  relative = std::remainder(relative, 2.0 * M_PI);  // [-pi, pi]
  if (relative <= -M_PI) relative += 2.0 * M_PI;
  r.phase_deg = relative * 180.0 / M_PI;
  r.offset = f.offset;
  r.settled_from = t[p.starts[s.first_period]];
  r.settled_periods = s.periods - s.first_period;
  r.dwell_periods = s.periods;
  r.settled = s.settled;
  r.scatter = s.scatter;
  r.fit_residual = f.amplitude > 0.0 ? f.rms_residual / f.amplitude : 0.0;
  return r;
}

Frf analyse_frf(const std::vector<double>& t, const std::vector<double>& x, const StepSweep& sweep,
                const FrfOptions& options) {
  if (t.size() != x.size()) throw InputError("FRF: the times and the response differ in length");
  Frf frf;
  for (const Dwell& d : sweep.dwells) {
    if (t.empty() || d.t_end > t.back() + 0.5 / d.frequency)
      throw InputError(describe(d) + ": ends at t = " + format_real(d.t_end) + ", after the last history sample (t = " +
                       (t.empty() ? std::string("none") : format_real(t.back())) + "): was the run cut short?");
    frf.points.push_back(analyse_dwell(t, x, d, options));
  }
  for (std::size_t i = 0; i < frf.points.size(); ++i)
    if (frf.points[i].amplitude > frf.points[frf.peak].amplitude) frf.peak = i;
  return frf;
}

}  // namespace pdamp::post
