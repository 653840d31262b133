// Key frames chosen for the cubic rebuild: 'optimal' under cubic (the DP over the Hermite
// segment cost) and the exact least-eq. 2 reference against brute force on tiny clips, 'nearopt'
// under cubic against them, and no method below 'optimal' on the cost it minimises.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "analysis/analyse.hpp"
#include "eval/interpolator.hpp"
#include "eval/metrics.hpp"
#include "features/curve.hpp"
#include "io/bvh.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/hermite_cost.hpp"
#include "keyframes/least_eq2.hpp"
#include "keyframes/methods.hpp"
#include "keyframes/nearopt.hpp"
#include "keyframes/optimal.hpp"
#include "motion/fk.hpp"
#include "support/eval_clips.hpp"
#include "support/prepared_clip.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

struct Prepared : mocapkf::testing::PreparedClip {
  using PreparedClip::PreparedClip;
  // Eq. 2's numerator (Σ of squared channel errors) as measure() reports it.
  double eq2_sum(const std::vector<int>& keys, Interpolation interp) const {
    return measure(keys, interp).paper_error * clip.frames() * clip.channels();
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

namespace {

keyframes::Params cubic_k(int k, int max_segment = 0) {
  keyframes::Params params;
  params.k = k;
  params.interpolation = Interpolation::Cubic;
  params.of<keyframes::Optimal>().max_segment = max_segment;
  return params;
}

// The cost optimal and nearopt minimise under cubic: the Hermite residual of the curves' own columns.
double hermite_total(const keyframes::Trajectory& u, const std::vector<int>& keys) {
  double sum = 0;
  for (std::size_t i = 1; i < keys.size(); ++i) sum += keyframes::hermite_segment_cost(u, keys[i - 1], keys[i]);
  return sum;
}

keyframes::Trajectory cubic_columns(const motion::Clip& c) {
  return keyframes::cubic_cost_columns(c, eval::KeyValues(c, Interpolation::Cubic), {});
}

}  // namespace

TEST(CubicSelect, OptimalAndNearoptUnderCubicEqualBruteForce) {
  for (int frames : {12, 14})
    for (unsigned seed : {4u, 5u, 6u}) {
      const Prepared p(small_clip(frames, seed));
      const keyframes::Trajectory u = cubic_columns(p.clip);
      for (int k : {3, 4, 5}) {
        double best = std::numeric_limits<double>::infinity();
        for_each_key_set(frames, k, [&](const std::vector<int>& s) { best = std::min(best, hermite_total(u, s)); });
        for (const char* method : {"optimal", "nearopt"}) {
          const std::vector<int> keys = keyframes::select(method, p.input(), cubic_k(k));
          ASSERT_EQ(keys.size(), static_cast<std::size_t>(k));
          EXPECT_NEAR(hermite_total(u, keys), best, 1e-9 * (1 + best))
              << method << " T " << frames << " seed " << seed << " K " << k;
        }
      }
    }
}

TEST(CubicSelect, NoMethodBelowOptimalUnderCubic) {
  for (const char* file : {"cmu_daz/09_06.bvh", "cmu_asfnames/16_01.bvh", "cmu_daz/02_03.bvh"}) {
    int first = 0;
    motion::Clip c = analysis::analysed_frames(io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/" + file), false, first);
    Prepared p(std::move(c));
    p.curve = features::compute_curve(p.clip.skeleton, p.positions, p.height);
    const keyframes::Trajectory u = cubic_columns(p.clip);
    const int amplitude_k = static_cast<int>(keyframes::select("amplitude", p.input(), {}).size());
    for (int k : {std::max(3, amplitude_k / 2), amplitude_k, 2 * amplitude_k}) {
      const double optimal = hermite_total(u, keyframes::select("optimal", p.input(), cubic_k(k)));
      // The old fixed limit's optimum is one of the sets the exact one is measured against.
      const double limited =
          hermite_total(u, keyframes::select("optimal", p.input(), cubic_k(k, std::max(64, 4 * p.clip.frames() / k))));
      EXPECT_LE(optimal, limited * (1 + 1e-9)) << file << " K " << k;
      for (const keyframes::MethodInfo& info : keyframes::method_infos()) {
        if (info.k == keyframes::KUse::None || std::string(info.id) == "optimal") continue;
        const std::vector<int> keys = keyframes::select(info.id, p.input(), cubic_k(k));
        if (static_cast<int>(keys.size()) != k) continue;
        EXPECT_LE(optimal, hermite_total(u, keys) * (1 + 1e-9)) << file << " " << info.id << " K " << k;
      }
    }
  }
}
