#include "features/lowess.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapkf::features {

namespace {

double tricube(double u) {
  const double a = 1.0 - u * u * u;
  return a * a * a;
}

// Weighted least-squares line through (j − i, y[j]) for j in [first, first + span), evaluated
// at offset 0. Offsets relative to i keep the sums small and well conditioned.
double local_line(const double* y, Eigen::Index i, Eigen::Index first, Eigen::Index span) {
  const double reach = static_cast<double>(std::max(i - first, first + span - 1 - i));
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (Eigen::Index j = first; j < first + span; ++j) {
    const double u = static_cast<double>(j - i);
    const double w = tricube(std::abs(u) / reach);
    s0 += w;
    s1 += w * u;
    s2 += w * u * u;
    t0 += w * y[j];
    t1 += w * u * y[j];
  }
  const double det = s0 * s2 - s1 * s1;
  if (std::abs(det) <= 1e-12 * s0 * s2) return t0 / s0;  // one effective point: local mean
  return (s2 * t0 - s1 * t1) / det;
}

}  // namespace

int lowess_span(int frames, double fraction, int min_span) {
  int span = std::max(min_span, static_cast<int>(std::lround(fraction * frames)));
  span = std::min(span, frames);
  if (span % 2 == 0) --span;
  return std::max(span, 1);
}

void lowess(const Eigen::VectorXd& y, int span, Eigen::VectorXd& out) {
  const Eigen::Index n = y.size();
  out.resize(n);
  Eigen::Index k = std::min<Eigen::Index>(span, n);
  if (k % 2 == 0) --k;
  if (k < 3) {
    out = y;
    return;
  }
  const Eigen::Index half = k / 2;
  const double* data = y.data();

  // Interior windows are all the same shape: weights once; the line's slope term vanishes
  // because the window is symmetric, so the fit is the weighted mean.
  std::vector<double> w(static_cast<std::size_t>(k));
  double weight_sum = 0;
  for (Eigen::Index j = 0; j < k; ++j) {
    w[static_cast<std::size_t>(j)] = tricube(std::abs(static_cast<double>(j - half)) / static_cast<double>(half));
    weight_sum += w[static_cast<std::size_t>(j)];
  }
  for (Eigen::Index i = half; i < n - half; ++i) {
    double t0 = 0;
    const double* window = data + (i - half);
    for (Eigen::Index j = 0; j < k; ++j) t0 += w[static_cast<std::size_t>(j)] * window[j];
    out[i] = t0 / weight_sum;
  }
  // Ends: the window is the first (last) k samples, off-centre.
  for (Eigen::Index i = 0; i < std::min(half, n); ++i) out[i] = local_line(data, i, 0, k);
  for (Eigen::Index i = std::max(n - half, half); i < n; ++i) out[i] = local_line(data, i, n - k, k);
}

}  // namespace mocapkf::features
