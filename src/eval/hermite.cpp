#include "eval/hermite.hpp"

namespace mocapkf::eval {

HermiteBasis hermite_basis(double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
}

void TangentWeights::set_length(int n, bool keep_weights) {
  if (n == n_ && (kept_ || !keep_weights)) return;
  n_ = n;
  kept_ = keep_weights;
  const std::size_t interior = n > 1 ? static_cast<std::size_t>(n - 1) : 0;
  w0_.assign(keep_weights ? interior : 0, 0.0);
  w1_.assign(keep_weights ? interior : 0, 0.0);
  sum_w0_ = sum_w1_ = sum_ws0_ = sum_ws1_ = 0.0;
  poly0_ = poly1_ = {};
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
  // h10 = s − 2s² + s³ and h11 = −s² + s³ (s = i / n), so each weight is a cubic in i without a
  // constant term; its coefficients in s, then divided by n^k for powers of i.
  std::array<double, 3> in_s0{}, in_s1{};
  if (interior == 1) {
    in_s0 = {1.0 / (a + c), -2.0 / (a + c), 1.0 / (a + c)};
    in_s1 = {0.0, -1.0 / (a + c), 1.0 / (a + c)};
  } else {
    in_s0 = {c / det, (b - 2.0 * c) / det, (c - b) / det};
    in_s1 = {-b / det, (2.0 * b - a) / det, (a - b) / det};
  }
  double scale = 1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    scale /= n;
    poly0_[k] = in_s0[k] * scale;
    poly1_[k] = in_s1[k] * scale;
  }
  for (std::size_t i = 0; i < interior; ++i) {
    const double s = static_cast<double>(i + 1) / n;
    const HermiteBasis h = hermite_basis(s);
    double w0, w1;
    if (interior == 1) {  // rank 1 (det = 0): the least-norm solution, (h10, h11)·e / (h10² + h11²)
      w0 = h.h10 / (a + c);
      w1 = h.h11 / (a + c);
    } else {  // the inverse of the normal matrix times (h10, h11)
      w0 = (c * h.h10 - b * h.h11) / det;
      w1 = (a * h.h11 - b * h.h10) / det;
    }
    if (keep_weights) {
      w0_[i] = w0;
      w1_[i] = w1;
    }
    sum_w0_ += w0;
    sum_w1_ += w1;
    sum_ws0_ += w0 * s;
    sum_ws1_ += w1 * s;
  }
}

}  // namespace mocapkf::eval
