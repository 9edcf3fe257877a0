#include "post/hilbert.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/FFT>

namespace pdamp::post {

std::vector<std::complex<double>> analytic_signal(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  if (n == 1) return {std::complex<double>(x[0], 0.0)};  // DC alone (and kissfft does not take n = 1)
  // A complex transform of the real data, so that the full spectrum is there to weight (Eigen's
  // real-input transform may hand back half a spectrum, depending on its flags).
  std::vector<std::complex<double>> spectrum, input(x.begin(), x.end()), z;
  Eigen::FFT<double> fft;
  fft.fwd(spectrum, input);
  // Weights: bin 0 (DC) x1; bins 1 .. ceil(n/2)-1 (positive frequencies) x2; for even n, bin n/2
  // (Nyquist, shared by both signs) x1; the rest (negative frequencies) x0.
  const std::size_t half = n / 2;
  const bool even = n % 2 == 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (k < (n + 1) / 2)
      spectrum[k] *= 2.0;
    else if (!(even && k == half))
      spectrum[k] = 0.0;
  }
  fft.inv(z, spectrum);  // Eigen scales the inverse by 1/n
  return z;
}

std::vector<double> envelope(const std::vector<std::complex<double>>& z) {
  std::vector<double> a(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) a[i] = std::abs(z[i]);
  return a;
}

std::vector<double> unwrapped_phase(const std::vector<std::complex<double>>& z) {
  std::vector<double> phase(z.size());
  double offset = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double raw = std::arg(z[i]);
    if (i > 0) {
      const double step = raw + offset - phase[i - 1];
      // Bring the step into [-pi, pi): the samples resolve the rotation (more than two per period).
      offset -= 2.0 * M_PI * std::floor((step + M_PI) / (2.0 * M_PI));
    }
    phase[i] = raw + offset;
  }
  return phase;
}

std::size_t next_smooth_length(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2, 3, 5, 7})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

}  // namespace pdamp::post
