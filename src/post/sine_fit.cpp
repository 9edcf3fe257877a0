#include "post/sine_fit.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"

namespace pdamp::post {

SineFit fit_sine(const std::vector<double>& t, const std::vector<double>& x, std::size_t first, std::size_t last,
                 double omega, double t0) {
  if (last > t.size() || last > x.size() || last < first + 3)
    throw InputError("sine fit: needs at least three samples");
  const Eigen::Index n = static_cast<Eigen::Index>(last - first);
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::size_t i = first + static_cast<std::size_t>(r);
    const double angle = omega * (t[i] - t0);
    design(r, 0) = 1.0;
    design(r, 1) = std::cos(angle);
    design(r, 2) = std::sin(angle);
    rhs(r) = x[i];
  }
  // Householder QR on the design matrix rather than the normal equations: it keeps the accuracy of
  // a short block (one forcing period sampled a few times), where the columns are far from
  // orthogonal.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  const double largest = std::abs(qr.matrixQR()(0, 0));
  if (qr.rank() < 3 || std::abs(qr.matrixQR()(2, 2)) < 1e-9 * largest)
    throw InputError("sine fit: the samples do not resolve a sinusoid at this frequency (too few samples per period?)");
  const Eigen::Vector3d p = qr.solve(rhs);
  SineFit fit;
  fit.offset = p(0);
  fit.cos_coef = p(1);
  fit.sin_coef = p(2);
  fit.amplitude = std::hypot(p(1), p(2));
  fit.phase = std::atan2(-p(2), p(1));
  fit.rms_residual = std::sqrt((design * p - rhs).squaredNorm() / static_cast<double>(n));
  fit.points = static_cast<std::size_t>(n);
  return fit;
}

}  // namespace pdamp::post
