#pragma once
// The analytic signal z(t) = x(t) + i H[x](t) of a uniformly sampled real signal (the paper's eq. 8):
// its modulus is the envelope (eq. 9) and its unwrapped argument the instantaneous phase.
#include <complex>
#include <vector>

namespace pdamp::post {

/// The discrete analytic signal of `x` (any length >= 1), by FFT: the spectrum's negative
/// frequencies set to zero, the positive ones doubled, DC (and, for an even length, the Nyquist
/// bin) kept, then the inverse transform. Re z equals x to round-off. The DFT treats x as one
/// period of a periodic signal, so samples near either end carry the edge effect of the jump
/// between x's last and first samples; callers trim them (ringdown.h). Cost O(n log n) for
/// lengths with small prime factors, up to O(n^2) for a large prime (see next_smooth_length).
std::vector<std::complex<double>> analytic_signal(const std::vector<double>& x);

/// |z| per sample (signal units): the envelope.
std::vector<double> envelope(const std::vector<std::complex<double>>& z);

/// arg z per sample, unwrapped (rad): successive values differ by less than pi, so the phase grows
/// steadily through a decay instead of jumping by 2 pi.
std::vector<double> unwrapped_phase(const std::vector<std::complex<double>>& z);

/// The smallest m >= n whose prime factors are all 2, 3, 5 or 7: a length to zero-pad to, so that the
/// FFT is fast (Eigen's kissfft takes O(n p) for a prime factor p). Such numbers are dense: m < 1.1 n
/// for n >= 100.
std::size_t next_smooth_length(std::size_t n);

}  // namespace pdamp::post
