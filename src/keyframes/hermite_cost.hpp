#pragma once
// The cost of bridging frames with a cubic Hermite whose end values are the two keys and whose
// two tangents are fitted by least squares to the frames in between (`--interp cubic`, per
// component): the cubic counterpart of segment_cost.hpp's chord, for 'optimal' and 'nearopt'.
//
// The closed form. Segment [a, b], L = b − a, inner frames τ = 1 … L − 1 at s = τ / L, per
// column z = x(a + τ) − x(a) and d = x(b) − x(a). With both tangents at the chord's slope (m = d)
// the Hermite is the straight line, so write m = d + δ: δ fits what the chord leaves, r = z − s·d,
// with the basis h10 = s(1 − s)², h11 = −s²(1 − s). Then
//   cost = Σ r² − gᵀ G⁻¹ g,   G = [Σ h10², Σ h10 h11; Σ h10 h11, Σ h11²],  g = [Σ h10 r, Σ h11 r],
// the chord's cost less what the fitted tangents take off. G depends on L only (power sums
// S_k = Σ s^k), and g on the time moments m_k = Σ s^k z (k ≤ 3): g1 = m1 − 2 m2 + m3 − d (S2 − 2 S3
// + S4), g2 = m3 − m2 − d (S4 − S3). A segment with one inner frame fits it exactly (cost 0, the
// least δ that does), with none costs 0.
#include <vector>

#include "keyframes/segment_cost.hpp"
#include "motion/clip.hpp"

namespace mocapkf::eval {
struct KeyValues;
}

namespace mocapkf::keyframes {

// What the closed form needs of a segment length: the basis sums.
struct HermiteSums {
  explicit HermiteSums(int length);
  double s1 = 0, s2 = 0;  // Σ s, Σ s²
  double c1 = 0, c2 = 0;  // Σ h10 s, Σ h11 s
  double g11 = 0, g12 = 0, g22 = 0;
  // 1 / (2 (g11 + g12)) and 1 / (2 (g11 − g12)): G's eigenvalues (g11 = g22), inverted; the
  // first is 0 for one inner frame (G singular), both for none.
  double inverse_plus = 0, inverse_minus = 0;
  // What fitted tangents take off one column's chord cost, from its d and moments m1 … m3.
  double gain(double d, double m1, double m2, double m3) const;
};

// Σ over columns of the fitted Hermite's squared error on the frames strictly inside [a, b]:
// the 2 × 2 normal equations solved per column, O((b − a) · columns). The reference the fast
// forms are tested against. 0 when b − a < 3.
double hermite_segment_cost(const Trajectory& u, int a, int b);

// out[L] = hermite_segment_cost(u, from, from + L) for L = 0 … longest (out[0..2] = 0), in one
// pass: the moments Σ τ^k z of each column grow by one frame per step, so O(longest · columns).
// `moments` is workspace.
void hermite_costs_from(const Trajectory& u, int from, int longest, std::vector<double>& out,
                        std::vector<double>& moments);

// Any segment's cost in O(columns · (1 + blocks it spans)), from time-moment prefix sums. Sums of
// t³ · x over a whole clip would lose every digit a short segment needs, so the sums restart
// every kBlock frames, each in its block's own time, and a segment adds up its blocks' sums
// moved to its own origin and first value. `values` T × C, `weights` C non-negative (empty: all 1): column c
// counts w_c times. Columns that never change are left out (they cost 0).
class HermiteSegmentCosts {
 public:
  HermiteSegmentCosts(const Trajectory& values, const std::vector<double>& weights);
  double operator()(int a, int b) const;  // a < b
  int frames() const { return frames_; }

 private:
  static constexpr int kBlock = 64;
  int frames_ = 0;
  int columns_ = 0;
  // Per block, every value is kept as v = x − (the block's first x), so no sum holds the
  // large numbers of a clip that travels.
  Trajectory x_;        // T × U: kept columns scaled by √w
  Trajectory base_;     // blocks × U: x of each block's first frame
  Trajectory moments_;  // T × 4U: row t, [k·U + c] = Σ over t's block up to t of (u − block start)^k v(u, c)
  std::vector<double> squares_;    // [t]: Σ over t's block up to t of Σ_c v(u, c)²
  std::vector<HermiteSums> sums_;  // [L]
};

// The columns the cubic rebuild fits its tangents to, as one trajectory for the costs above:
// each rotation track's components (KeyValues::rotations: a joint's quaternion, or the (cos, sin)
// of half the angle of each axis of a 1- or 2-channel joint), scaled by 360/π so that a small
// rotation error of θ degrees counts θ², as a turn about one axis does in eq. 2's Euler channels;
// then every other channel (positions, joints whose axes are no Euler order) as its own values.
// `weights` (C channel weights, or empty for all 1) scale them, a track by its first channel's.
Trajectory cubic_cost_columns(const motion::Clip& clip, const eval::KeyValues& cubic,
                              const std::vector<double>& weights);

}  // namespace mocapkf::keyframes

// 'nearopt''s steps (nearopt.hpp) over this cost, for --interp cubic; defined in nearopt.cpp.
namespace mocapkf::keyframes::nearopt {
double total_cost(const HermiteSegmentCosts& cost, const std::vector<int>& keys);
std::vector<int> select(const HermiteSegmentCosts& cost, int k);
bool band_refine(const HermiteSegmentCosts& cost, std::vector<int>& keys, int radius, int stride);
}  // namespace mocapkf::keyframes::nearopt
