// Key frames chosen for the cubic rebuild: 'optimal' under cubic (the DP over the Hermite
// segment cost) and the exact least-eq. 2 reference against brute force on tiny clips, 'nearopt'
// under cubic against them, and no method below 'optimal' on the cost it minimises.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "eval/metrics.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/hermite_cost.hpp"
#include "keyframes/least_eq2.hpp"
#include "keyframes/methods.hpp"
#include "keyframes/nearopt.hpp"
#include "keyframes/optimal.hpp"
#include "motion/fk.hpp"
#include "support/eval_clips.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

struct Prepared {
  motion::Clip clip;
  motion::ClipPositions positions;
  features::FeatureCurve curve;
  double height;
  explicit Prepared(motion::Clip c)
      : clip(std::move(c)),
        positions(motion::forward_kinematics(clip)),
        height(motion::skeleton_height(clip.skeleton)) {}
  keyframes::SelectionInput input() const { return {clip, positions, curve, height}; }
  // Eq. 2's numerator (Σ of squared channel errors) as measure() reports it.
  double eq2_sum(const std::vector<int>& keys, Interpolation interp) const {
    return eval::measure(clip, positions, keys, interp, height).paper_error * clip.frames() * clip.channels();
  }
};

// Smooth random motion on a 2-joint rig (a root that moves and turns, an arm with 3 rotations).
motion::Clip small_clip(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jerk(0.0, 1.0);
  motion::ChannelMatrix v(frames, 8);
  for (int c = 0; c < 8; ++c) {
    double x = 10.0 * c, speed = 0.0;
    for (int t = 0; t < frames; ++t) {
      speed += (c < 2 ? 0.5 : 4.0) * jerk(rng);
      x += speed;
      v(t, c) = x;
    }
  }
  return clip(
      {joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}),
       joint("arm", 0, {0, 5, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("hand", 1, {3, 0, 0}, {})},
      v, 1.0);
}

void for_each_key_set(int frames, int k, const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> keys{0};
  std::function<void(int)> grow = [&](int next) {
    if (static_cast<int>(keys.size()) == k - 1) {
      keys.push_back(frames - 1);
      visit(keys);
      keys.pop_back();
      return;
    }
    for (int t = next; t < frames - 1; ++t) {
      keys.push_back(t);
      grow(t + 1);
      keys.pop_back();
    }
  };
  grow(1);
}

}  // namespace

TEST(CubicSelect, LeastCostKeysOverTheHermiteCostEqualBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Prepared p(small_clip(13, seed));
    const keyframes::Trajectory u = p.clip.values;
    for (int k : {3, 4, 5}) {
      std::vector<double> moments;
      const std::vector<int> keys = keyframes::least_cost_keys(13, k, 12, [&](int a, std::vector<double>& cost) {
        keyframes::hermite_costs_from(u, a, static_cast<int>(cost.size()) - 1, cost, moments);
      });
      auto total = [&](const std::vector<int>& s) {
        double sum = 0;
        for (std::size_t i = 1; i < s.size(); ++i) sum += keyframes::hermite_segment_cost(u, s[i - 1], s[i]);
        return sum;
      };
      double best = std::numeric_limits<double>::infinity();
      for_each_key_set(13, k, [&](const std::vector<int>& s) { best = std::min(best, total(s)); });
      EXPECT_NEAR(total(keys), best, 1e-9 * (1 + best)) << seed << " K=" << k;
      EXPECT_EQ(keys.size(), static_cast<std::size_t>(k));
    }
  }
}

TEST(CubicSelect, ExactLeastEq2EqualsBruteForce) {
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    const Prepared p(small_clip(12, 9));
    for (int k : {3, 4}) {
      const std::vector<int> keys = keyframes::exact::least_eq2_keys(p.input(), interp, k, 0);
      double best = std::numeric_limits<double>::infinity();
      for_each_key_set(12, k, [&](const std::vector<int>& s) { best = std::min(best, p.eq2_sum(s, interp)); });
      EXPECT_NEAR(p.eq2_sum(keys, interp), best, 1e-9 * (1 + best)) << eval::to_string(interp) << " K=" << k;
    }
  }
}

TEST(CubicSelect, NearoptOverTheHermiteCostIsNearTheOptimum) {
  const motion::Clip c = mocapkf::testing::cmu_like_clip(600, 4);
  const keyframes::HermiteSegmentCosts cost(c.values, {});
  const keyframes::Trajectory u = c.values;
  for (int k : {12, 30, 60}) {
    std::vector<double> moments;
    const std::vector<int> best = keyframes::least_cost_keys(600, k, 599, [&](int a, std::vector<double>& out) {
      keyframes::hermite_costs_from(u, a, static_cast<int>(out.size()) - 1, out, moments);
    });
    const std::vector<int> near = keyframes::nearopt::select(cost, k);
    ASSERT_EQ(near.size(), static_cast<std::size_t>(k));
    const double optimum = keyframes::nearopt::total_cost(cost, best);
    const double found = keyframes::nearopt::total_cost(cost, near);
    EXPECT_GE(found, optimum * (1 - 1e-9)) << k;
    EXPECT_LE(found, optimum * 1.10) << k;
  }
}
