#pragma once
// Cubic Hermite segments and their least-squares tangents: the curve model of --interp cubic
// (docs/animation.md). On s ∈ [0, 1] from key value p0 to p1, with tangents m0, m1 in units of
// the segment (a tangent per second is m / the segment's duration):
//   p(s) = h00(s)·p0 + h10(s)·m0 + h01(s)·p1 + h11(s)·m1,
// the segment of a glTF 2.0 CUBICSPLINE sampler (spec, Appendix C).
#include <array>
#include <vector>

namespace mocapkf::eval {

struct HermiteBasis {
  double h00, h10, h01, h11;
};

// The four basis polynomials at s: 2s³ − 3s² + 1, s³ − 2s² + s, −2s³ + 3s², s³ − s².
HermiteBasis hermite_basis(double s);

inline double hermite(const HermiteBasis& h, double p0, double m0, double p1, double m1) {
  return h.h00 * p0 + h.h10 * m0 + h.h01 * p1 + h.h11 * m1;
}

// The tangents of a segment of n = b − a frames fitted by least squares to its interior frames
// a + i (s_i = i / n, 0 < i < n). With the chord c = p1 − p0, the curve is the straight line plus
// h10·(m0 − c) + h11·(m1 − c), so the deviations d = (m0 − c, m1 − c) solve 2×2 normal equations
// in the residuals e_i = y_i − (p0 + s_i·c); the matrix depends only on n, so the solution is
// d_k = Σ_i w_k[i]·e_i with weights made once per length. The weights fold the line in:
// d_k = Σ_i w_k[i]·y_i − p0·W_k − c·S_k (W_k = Σ w_k[i], S_k = Σ w_k[i]·s_i), so a segment's fit
// is one weighted sum per component (`tangents`).
// Degenerate lengths: n = 1 (no interior frame) takes the chord for both tangents (the segment is
// the straight line); n = 2 (one interior frame, a rank-1 system) takes the least-norm d, the
// tangents nearest the chord that pass exactly through the interior frame. Never NaN.
class TangentWeights {
 public:
  // Makes the weights for segments of n ≥ 1 frames (O(n); nothing when n is the current length).
  // `keep_weights` false: only what tangents(), poly0() and poly1() read, w0() and w1() left
  // empty (the same values: each weight is still computed, just not stored).
  void set_length(int n, bool keep_weights = true);
  int length() const { return n_; }
  // Interior frame i (1 ≤ i < n) is entry i − 1.
  const double* w0() const { return w0_.data(); }
  const double* w1() const { return w1_.data(); }
  // The same weights as polynomials in i: w0[i − 1] = Σ_k poly0()[k]·i^(k+1) (k = 0, 1, 2), and
  // w1 alike, so y0 = Σ_k poly0()[k]·M_(k+1) from the moments M_j = Σ_i i^j·y_i.
  const std::array<double, 3>& poly0() const { return poly0_; }
  const std::array<double, 3>& poly1() const { return poly1_; }
  // The fitted tangents from the key values and the interior frames' weighted sums
  // y0 = Σ w0[i]·y_i, y1 = Σ w1[i]·y_i. T: double, or a vector of doubles (GCC's vector
  // extension), each element as a double alone.
  template <class T>
  void tangents(T p0, T p1, T y0, T y1, T& m0, T& m1) const {
    const T c = p1 - p0;
    m0 = c + (y0 - p0 * sum_w0_ - c * sum_ws0_);
    m1 = c + (y1 - p0 * sum_w1_ - c * sum_ws1_);
  }

 private:
  int n_ = 0;
  bool kept_ = false;  // w0_ and w1_ hold n_'s weights
  std::vector<double> w0_, w1_;
  std::array<double, 3> poly0_{}, poly1_{};
  double sum_w0_ = 0.0, sum_w1_ = 0.0, sum_ws0_ = 0.0, sum_ws1_ = 0.0;
};

}  // namespace mocapkf::eval
