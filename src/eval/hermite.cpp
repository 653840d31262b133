#include "eval/hermite.hpp"

namespace mocapkf::eval {

HermiteBasis hermite_basis(double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
}

void TangentWeights::set_length(int n) {
  if (n == n_) return;
  n_ = n;
  const std::size_t interior = n > 1 ? static_cast<std::size_t>(n - 1) : 0;
  w0_.assign(interior, 0.0);
  w1_.assign(interior, 0.0);
  sum_w0_ = sum_w1_ = sum_ws0_ = sum_ws1_ = 0.0;
  if (interior == 0) return;  // n = 1: the chord
  // The normal matrix [[Σ h10², Σ h10·h11], [Σ h10·h11, Σ h11²]].
  double a = 0.0, b = 0.0, c = 0.0;
  for (std::size_t i = 0; i < interior; ++i) {
    const HermiteBasis h = hermite_basis(static_cast<double>(i + 1) / n);
    a += h.h10 * h.h10;
    b += h.h10 * h.h11;
    c += h.h11 * h.h11;
  }
  const double det = a * c - b * b;
  for (std::size_t i = 0; i < interior; ++i) {
    const double s = static_cast<double>(i + 1) / n;
    const HermiteBasis h = hermite_basis(s);
    if (interior == 1) {  // rank 1 (det = 0): the least-norm solution, (h10, h11)·e / (h10² + h11²)
      w0_[i] = h.h10 / (a + c);
      w1_[i] = h.h11 / (a + c);
    } else {  // the inverse of the normal matrix times (h10, h11)
      w0_[i] = (c * h.h10 - b * h.h11) / det;
      w1_[i] = (a * h.h11 - b * h.h10) / det;
    }
    sum_w0_ += w0_[i];
    sum_w1_ += w1_[i];
    sum_ws0_ += w0_[i] * s;
    sum_ws1_ += w1_[i] * s;
  }
}

}  // namespace mocapkf::eval
