#include "eval/euler_batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "eval/angles.hpp"
#include "motion/target_clones.hpp"

// This file is compiled with -fno-trapping-math (src/CMakeLists.txt): GCC then evaluates both
// arms of a select on floating-point values, so these loops vectorise; no value changes.

namespace mocapkf::eval {

namespace {
// std::clamp(v, −1.0, 1.0) by value (NaN stays NaN), which vectorises where the reference does not.
inline double clamp_unit(double v) { return v < -1.0 ? -1.0 : (1.0 < v ? 1.0 : v); }
}  // namespace

MOCAPKF_AVX2_CLONES
void quaternions_to_euler_fast(motion::EulerOrder order, std::size_t n, const double* x, const double* y,
                               const double* z, const double* w, double* __restrict a0, double* __restrict a1,
                               double* __restrict a2, double* __restrict scratch) {
  // quaternion_to_euler_fast's steps with the order's indices fixed before the loops: its matrix
  // entries m[r][c] = 2 u_r u_c ± 2 u_s u_w (s the third index; − when c follows r cyclically)
  // and 1 − (2 u_a u_a + 2 u_b u_b) on the diagonal, the same products and sums (doubling is
  // exact, so which factor is doubled does not matter). The first pass leaves the middle angle's
  // argument in a1 and the two atan2's in (a0, x0) and (a2, x2), the locked branch's already
  // chosen (its last angle as atan2(0, 1) = +0); the second takes asin or acos; the third the atan2s.
  const int i = static_cast<int>(order.axes[0]);
  const int j = static_cast<int>(order.axes[1]);
  const int l = 3 - i - j;
  const bool proper = order.axes[2] == order.axes[0];
  const double e = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  auto sign = [](int r, int c) { return (c - r + 3) % 3 == 1 ? -1.0 : 1.0; };
  const double s_il = sign(i, l), s_jl = sign(j, l), s_ij = sign(i, j), s_lj = sign(l, j), s_ji = sign(j, i),
               s_li = sign(l, i);
  const std::array<const double*, 3> axes{x, y, z};
  const double* __restrict pi = axes[static_cast<std::size_t>(i)];
  const double* __restrict pj = axes[static_cast<std::size_t>(j)];
  const double* __restrict pl = axes[static_cast<std::size_t>(l)];
  double* __restrict x0 = scratch;
  double* __restrict x2 = scratch + n;
  constexpr double kLocked = 1.0 - 1e-12;
  // Eigen's normalized(): the squared norm summed as its packets do, then each component / its
  // root (unless it is 0). The roots in a loop of their own: sqrt's errno path is a branch.
  for (std::size_t t = 0; t < n; ++t) x0[t] = (x[t] * x[t] + z[t] * z[t]) + (y[t] * y[t] + w[t] * w[t]);
  for (std::size_t t = 0; t < n; ++t) x2[t] = x0[t] > 0.0 ? std::sqrt(x0[t]) : 1.0;
    // The unit quaternion's components about the order's axes and its matrix entries that both
    // kinds of order read.
#define MOCAPKF_UNIT_AND_SHARED_ENTRIES                                                   \
  const double root = x2[t];                                                              \
  const double ui = pi[t] / root, uj = pj[t] / root, ul = pl[t] / root, uw = w[t] / root; \
  const double ti = 2.0 * ui, tj = 2.0 * uj, tl = 2.0 * ul;                               \
  const double m_lj = tl * uj + s_lj * (ti * uw);                                         \
  const double m_jj = 1.0 - (ti * ui + tl * ul);                                          \
  const double m_ij = ti * uj + s_ij * (tl * uw);                                         \
  const double m_ii = 1.0 - (tj * uj + tl * ul);                                          \
  const double m_il = ti * ul + s_il * (tj * uw)
  if (!proper) {
    for (std::size_t t = 0; t < n; ++t) {
      MOCAPKF_UNIT_AND_SHARED_ENTRIES;
      const double m_jl = tj * ul + s_jl * (ti * uw);
      const double m_ll = 1.0 - (ti * ui + tj * uj);
      const double sb = clamp_unit(e * m_il);
      const bool free = std::abs(sb) < kLocked;
      a1[t] = sb;
      a0[t] = free ? -e * m_jl : e * m_lj;
      x0[t] = free ? m_ll : m_jj;
      a2[t] = free ? -e * m_ij : 0.0;
      x2[t] = free ? m_ii : 1.0;
    }
  } else {
    for (std::size_t t = 0; t < n; ++t) {
      MOCAPKF_UNIT_AND_SHARED_ENTRIES;
      const double m_ji = tj * ui + s_ji * (tl * uw);
      const double m_li = tl * ui + s_li * (tj * uw);
      const double cb = clamp_unit(m_ii);
      const bool free = std::abs(cb) < kLocked;
      a1[t] = cb;
      a0[t] = free ? m_ji : e * m_lj;
      x0[t] = free ? -e * m_li : m_jj;
      a2[t] = free ? m_ij : 0.0;
      x2[t] = free ? e * m_il : 1.0;
    }
  }
#undef MOCAPKF_UNIT_AND_SHARED_ENTRIES
  if (proper)
    for (std::size_t t = 0; t < n; ++t) a1[t] = std::acos(a1[t]);
  else
    for (std::size_t t = 0; t < n; ++t) a1[t] = std::asin(a1[t]);
  for (std::size_t t = 0; t < n; ++t) {
    a0[t] = atan2_fast(a0[t], x0[t]);
    a2[t] = atan2_fast(a2[t], x2[t]);
  }
}

// set_euler's steps, every rotation's second triple computed and then selected or not.
MOCAPKF_AVX2_CLONES
void nearest_euler_triples(bool proper, std::size_t n, const double* __restrict a0, const double* __restrict a1,
                           const double* __restrict a2, double* __restrict e0, double* __restrict e1,
                           double* __restrict e2) {
  // The second triple's middle angle −a1 or π − a1 as offset + (−a1): −0 + x is x, zeros' signs included.
  const double offset = proper ? -0.0 : 180.0;
  for (std::size_t t = 0; t < n; ++t) {
    const double f0 = motion::rad_to_deg(a0[t]), f1 = motion::rad_to_deg(a1[t]), f2 = motion::rad_to_deg(a2[t]);
    const double v0 = nearest_turn(f0, e0[t]), v1 = nearest_turn(f1, e1[t]), v2 = nearest_turn(f2, e2[t]);
    const double distance = (v0 - e0[t]) * (v0 - e0[t]) + (v1 - e1[t]) * (v1 - e1[t]) + (v2 - e2[t]) * (v2 - e2[t]);
    const double w0 = nearest_turn(f0 + 180.0, e0[t]), w1 = nearest_turn(offset + -f1, e1[t]),
                 w2 = nearest_turn(f2 + 180.0, e2[t]);
    const double second = (w0 - e0[t]) * (w0 - e0[t]) + (w1 - e1[t]) * (w1 - e1[t]) + (w2 - e2[t]) * (w2 - e2[t]);
    const bool take_second = !(distance < 90.0 * 90.0) && second < distance;
    e0[t] = take_second ? w0 : v0;
    e1[t] = take_second ? w1 : v1;
    e2[t] = take_second ? w2 : v2;
  }
}

}  // namespace mocapkf::eval
