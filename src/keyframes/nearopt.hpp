#pragma once
// The 'nearopt' selector's steps as plain functions, so each can be tested on its own: eq. 2
// segment costs in O(C) from prefix sums, a dynamic program over a coarse grid of frames, and
// banded dynamic programs that move every key at once within a shrinking radius
// (docs/keyframes.md, "nearopt").
#include <vector>

#include <Eigen/Core>

#include "keyframes/method.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::keyframes {

struct Nearopt {
  static constexpr MethodInfo info{"nearopt",
                                   "exactly K key frames within a few per cent of optimal's eq. 2 error, fast (ours)",
                                   KUse::Required, Role::Ours};
  struct Settings {
    bool position_cost = false;  // minimise channel errors weighted by the joint-position error they cause
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"position_cost", x.position_cost, "nearopt-position",
              "minimise a joint-position proxy instead of eq. 2 (true/false)"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::nearopt {

// cost(a, b) = Σ over frames a < t < b and channels c of w_c · (x(t, c) − x̂(t, c))², x̂ the
// straight line from x(a, ·) to x(b, ·): the eq. 2 numerator of the segment when w = 1 and x
// holds the clip's values with rotations unwrapped. O(T · C) prefix sums once, then O(C) for any
// segment, whatever its length.
class SegmentCosts {
 public:
  // `values`: T × C. `weights`: C non-negative weights, or empty for all 1.
  SegmentCosts(const motion::ChannelMatrix& values, const std::vector<double>& weights);

  double operator()(int a, int b) const;  // a < b; 0 when b − a < 2
  int frames() const { return static_cast<int>(x_.rows()); }

 private:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // Values centred per channel (prefix sums then stay small) and scaled by √w.
  Matrix x_;
  Matrix sum_x_;                // row i: Σ_{s < i} x(s, ·)
  Matrix sum_tx_;               // row i: Σ_{s < i} s · x(s, ·)
  std::vector<double> sum_xx_;  // [i]: Σ_{s < i} Σ_c x(s, c)²
};

// Σ of cost over the segments between consecutive keys.
double total_cost(const SegmentCosts& cost, const std::vector<int>& keys);

// Exactly k keys (sorted, unique, 0 and T − 1 included; every frame when k ≥ T) of near-least
// total cost: the exact DP over a grid of stride ≈ a third of the mean gap, then band_refine at
// halving strides down to 1, then band_refine(radius 2, stride 1) until nothing moves.
// Throws std::invalid_argument for k < 2 (with T ≥ 2).
std::vector<int> select(const SegmentCosts& cost, int k);

// One banded DP: key i (inner keys only) may move to keys[i] + j · stride for |j · stride| ≤
// radius, all keys at once, and the least-cost set of such moves is taken (ties: no move). The
// current set is one of the choices, so the result is never worse. Returns true if any key moved.
bool band_refine(const SegmentCosts& cost, std::vector<int>& keys, int radius, int stride);

// Per channel, the weight that turns a squared channel error into the squared joint-position
// error it causes, averaged over the skeleton's joints (the position-error setting): 1 for a
// position channel; for a rotation channel of joint j, (π/180)² · ⅔ · Σ_{d below j} r²_jd / J,
// r_jd the distance from j to joint d (end sites included), averaged over a sample of frames,
// ⅔ the mean squared sine between a random axis and the lever arm.
std::vector<double> position_weights(const motion::Skeleton& skeleton, const motion::ClipPositions& positions);

}  // namespace mocapkf::keyframes::nearopt
