// The 'optimal' and 'budget' selectors against brute force and exact minima, on hand-made clips and fixtures.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "analysis/analyse.hpp"
#include "eval/angles.hpp"
#include "eval/metrics.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/methods.hpp"
#include "keyframes/nearopt.hpp"
#include "motion/fk.hpp"
#include "support/eval_clips.hpp"
#include "support/prepared_clip.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::cmu_like_clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

using Prepared = mocapkf::testing::PreparedClip;  // optimal and budget need no curve

std::vector<int> select(const char* method, const Prepared& p, keyframes::Params params) {
  return keyframes::select(method, p.input(), params);
}

keyframes::Params with_k(int k, int max_segment = 0) {
  keyframes::Params params;
  params.k = k;
  params.of<keyframes::Optimal>().max_segment = max_segment;
  return params;
}

keyframes::Params with_budget(double budget, Interpolation interp = Interpolation::Linear) {
  keyframes::Params params;
  params.of<keyframes::Budget>().budget = budget;
  params.of<keyframes::BudgetExact>().budget = budget;
  params.interpolation = interp;
  return params;
}

void expect_valid_keys(const std::vector<int>& keys, int frames) {
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), frames - 1);
  for (std::size_t i = 1; i < keys.size(); ++i) EXPECT_LT(keys[i - 1], keys[i]);
}

// Random-walk motion on a 2-joint rig whose root yaw starts at 175° and so crosses ±180°.
motion::Clip random_small_clip(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(-15.0, 15.0), move(-2.0, 2.0);
  motion::ChannelMatrix v(frames, 7);
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < 7; ++c) {
      const bool position = c < 2;
      const double start = c == 2 ? 175.0 : 0.0;
      double x = t == 0 ? start : v(t - 1, c) + (position ? move(rng) : turn(rng));
      if (!position) x -= 360.0 * std::ceil((x - 180.0) / 360.0);
      v(t, c) = x;
    }
  return clip(
      {joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zrotation, CK::Xrotation}),
       joint("arm", 0, {0, 5, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("hand", 1, {3, 0, 0}, {})},
      v, 1.0);
}

// Every sorted subset of k frames of [0, frames) holding 0 and frames − 1 whose gaps are ≤ max_gap.
void for_each_key_set(int frames, int k, int max_gap, const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> keys{0};
  std::function<void(int)> grow = [&](int next) {
    const int placed = static_cast<int>(keys.size());
    if (placed == k - 1) {
      if (frames - 1 - keys.back() <= max_gap) {
        keys.push_back(frames - 1);
        visit(keys);
        keys.pop_back();
      }
      return;
    }
    for (int t = next; t < frames - 1; ++t) {
      if (t - keys.back() > max_gap) break;
      keys.push_back(t);
      grow(t + 1);
      keys.pop_back();
    }
  };
  grow(1);
}

std::vector<int> uniform_keys(int frames, int k) {
  std::vector<int> keys;
  for (int i = 0; i < k; ++i)
    keys.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (k - 1))));
  return keys;
}

// For every segment [a, b] of the clip, the max joint error (cm) of its frames rebuilt from a
// and b alone, measured by eval::measure on the sliced clip: the feasibility graph of any budget.
std::vector<std::vector<double>> segment_errors(const Prepared& p, Interpolation interp) {
  const int frames = p.clip.frames();
  std::vector<std::vector<double>> error(static_cast<std::size_t>(frames),
                                         std::vector<double>(static_cast<std::size_t>(frames), 0.0));
  for (int a = 0; a < frames; ++a)
    for (int b = a + 2; b < frames; ++b) {
      std::vector<int> span;
      for (int t = a; t <= b; ++t) span.push_back(t);
      const motion::Clip slice = motion::select_frames(p.clip, span);
      const motion::ClipPositions positions = p.positions.middleRows(a, b - a + 1);
      error[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
          eval::measure(slice, positions, {0, b - a}, interp, p.height).pos_max_cm;
    }
  return error;
}

// The exact fewest keys meeting `budget`: shortest path over the feasible segments.
int exact_budget_count(const std::vector<std::vector<double>>& error, double budget) {
  const std::size_t frames = error.size();
  std::vector<int> fewest(frames, std::numeric_limits<int>::max());
  fewest[0] = 1;
  for (std::size_t b = 1; b < frames; ++b)
    for (std::size_t a = 0; a < b; ++a)
      if (error[a][b] <= budget) fewest[b] = std::min(fewest[b], fewest[a] + 1);
  return fewest.back();
}

}  // namespace

TEST(Optimal, EqualsBruteForceOnSmallClips) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    for (int frames : {6, 11, 14}) {
      const Prepared p(random_small_clip(frames, seed));
      for (int k : {2, 3, 4, 5, 7}) {
        if (k > frames) continue;
        double best = std::numeric_limits<double>::infinity();
        for_each_key_set(frames, k, frames,
                         [&](const std::vector<int>& keys) { best = std::min(best, p.measure(keys).paper_error); });
        const std::vector<int> keys = select("optimal", p, with_k(k));
        ASSERT_EQ(static_cast<int>(keys.size()), k);
        expect_valid_keys(keys, frames);
        EXPECT_NEAR(p.measure(keys).paper_error, best, 1e-9 * (1.0 + best))
            << "seed " << seed << " T " << frames << " K " << k;
      }
    }
  }
}

TEST(Optimal, ExactWithinTheMaximumSegmentLength) {
  for (unsigned seed = 5; seed <= 7; ++seed) {
    const Prepared p(random_small_clip(14, seed));
    for (int max_segment : {3, 5}) {
      for (int k : {5, 6}) {
        if ((k - 1) * max_segment < 13) continue;
        double best = std::numeric_limits<double>::infinity();
        for_each_key_set(14, k, max_segment,
                         [&](const std::vector<int>& keys) { best = std::min(best, p.measure(keys).paper_error); });
        const std::vector<int> keys = select("optimal", p, with_k(k, max_segment));
        for (std::size_t i = 1; i < keys.size(); ++i) EXPECT_LE(keys[i] - keys[i - 1], max_segment);
        EXPECT_NEAR(p.measure(keys).paper_error, best, 1e-9 * (1.0 + best))
            << "seed " << seed << " Lmax " << max_segment;
      }
    }
  }
}

TEST(Optimal, EdgeCountsAndErrors) {
  const Prepared p(random_small_clip(12, 9));
  EXPECT_EQ(select("optimal", p, with_k(2)), (std::vector<int>{0, 11}));
  EXPECT_EQ(select("optimal", p, with_k(12)), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_THROW(select("optimal", p, keyframes::Params{}), std::invalid_argument);
  EXPECT_THROW(select("optimal", p, with_k(1)), std::invalid_argument);
  EXPECT_EQ(select("optimal", p, with_k(13)).size(), 12u);  // K ≥ T: every frame, as for every method
  EXPECT_THROW(select("optimal", p, with_k(4, -1)), std::invalid_argument);
  EXPECT_THROW(select("optimal", p, with_k(3, 5)), std::invalid_argument);  // 2 × 5 < 11 frames to cover
  EXPECT_EQ(keyframes::find_method("optimal").k, keyframes::KUse::Required);
  EXPECT_EQ(keyframes::parameters_json("optimal", with_k(7))["k"], 7);
}

TEST(Optimal, NeverWorseThanUniformOnALongClip) {
  const Prepared p(cmu_like_clip(600, 11));
  for (int k : {5, 10, 20, 40}) {
    const std::vector<int> keys = select("optimal", p, with_k(k));
    ASSERT_EQ(static_cast<int>(keys.size()), k);
    expect_valid_keys(keys, 600);
    const double optimal = p.measure(keys).paper_error;
    const double uniform = p.measure(uniform_keys(600, k)).paper_error;
    EXPECT_LE(optimal, uniform) << "K " << k;
    EXPECT_GT(optimal, 0.0);
  }
}

TEST(Optimal, LinearMotionNeedsNothingBetweenTheEnds) {
  motion::ChannelMatrix v(50, 6);
  for (int t = 0; t < 50; ++t) v.row(t) << 0.5 * t, 17.0, -0.2 * t, 170.0 + 1.5 * t, 2.0 * t - 40.0, 0.0;
  for (int t = 0; t < 50; ++t) v(t, 3) -= 360.0 * std::ceil((v(t, 3) - 180.0) / 360.0);  // crosses ±180°
  const Prepared p(
      clip({joint("root", -1, {0, 0, 0},
                  {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}),
            joint("tip", 0, {0, 10, 0}, {})},
           v, 1.0));
  const std::vector<int> keys = select("optimal", p, with_k(2));
  EXPECT_NEAR(p.measure(keys).paper_error, 0.0, 1e-18);
  const std::vector<int> budget_keys = select("budget", p, with_budget(1e-6));
  EXPECT_EQ(budget_keys, (std::vector<int>{0, 49}));
}

TEST(Budget, MeetsItsToleranceAndNeverLosesKeysAsItTightens) {
  for (unsigned seed : {21u, 22u}) {
    const Prepared p(cmu_like_clip(480, seed));
    for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
      int previous = 0;
      for (double budget : {20.0, 8.0, 4.0, 2.0, 1.0, 0.5, 0.25, 0.1}) {
        const std::vector<int> keys = select("budget", p, with_budget(budget, interp));
        expect_valid_keys(keys, 480);
        const eval::Metrics m = p.measure(keys, interp);
        EXPECT_LE(m.pos_max_cm, budget) << "seed " << seed << " budget " << budget;
        // measure's within-1 cm count judges a frame as budget does: at ≤ 1 cm every frame is in.
        if (budget <= 1.0) {
          EXPECT_EQ(m.frames_within_1cm, m.frames) << "seed " << seed << " budget " << budget;
        }
        EXPECT_GE(static_cast<int>(keys.size()), previous) << "seed " << seed << " budget " << budget;
        previous = static_cast<int>(keys.size());
      }
      EXPECT_GT(previous, 20);
    }
  }
}

TEST(Budget, PercentOfHeightWhenTheUnitIsUnknown) {
  const Prepared p(cmu_like_clip(240, 23, 0.0));
  const std::vector<int> keys = select("budget", p, with_budget(0.5));  // 0.5% of 30.8 units
  const eval::Metrics m = p.measure(keys);
  EXPECT_TRUE(std::isnan(m.pos_max_cm));
  EXPECT_LE(m.pos_max_pct, 0.5);
  EXPECT_GT(keys.size(), 2u);
}

TEST(Budget, ZeroToleranceKeepsEveryFrameOfCurvedMotion) {
  const Prepared p(cmu_like_clip(40, 24));
  const std::vector<int> keys = select("budget", p, with_budget(0.0));
  EXPECT_EQ(keys.size(), 40u);
  EXPECT_EQ(p.measure(keys).pos_max, 0.0);
}

TEST(Budget, DefaultsTo1AndANegativeToleranceThrows) {
  const Prepared p(cmu_like_clip(20, 25));
  // Without an interpolation named, budget's own: cubic.
  EXPECT_EQ(select("budget", p, keyframes::Params{}), select("budget", p, with_budget(1.0, Interpolation::Cubic)));
  EXPECT_EQ(keyframes::interpolation_for("budget", keyframes::Params{}), Interpolation::Cubic);
  EXPECT_EQ(keyframes::interpolation_for("budget", with_budget(1.0)), Interpolation::Linear);
  EXPECT_EQ(keyframes::interpolation_for("nearopt", keyframes::Params{}), Interpolation::Linear);
  keyframes::Params unset;
  unset.of<keyframes::Budget>().budget.reset();
  EXPECT_THROW(select("budget", p, unset), std::invalid_argument);
  EXPECT_THROW(select("budget", p, with_budget(-1.0)), std::invalid_argument);
  EXPECT_THROW(select("budget", p, with_budget(std::nan(""))), std::invalid_argument);
  EXPECT_EQ(keyframes::find_method("budget").k, keyframes::KUse::None);
}

TEST(Budget, StepsOverAnInfeasibleLengthToAFeasibleOneBeyond) {
  // The root slides along x: 0, 0, 2.5, 3 (cm). Rebuilt from frames 0 and 2, frame 1 is at
  // 1.25, 1.25 cm off; from 0 and 3, frames 1 and 2 are at 1 and 2, 1 and 0.5 cm off. With a
  // 1.1 cm budget, [0, 2] is infeasible but the longer [0, 3] is feasible: two keys suffice,
  // though a search that stops at the first infeasible length keeps three.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(4, 3);
  v(2, 0) = 2.5;
  v(3, 0) = 3.0;
  const Prepared p(clip(
      {joint("Hips", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}), joint("Head", 0, {0, 100, 0}, {})},
      v, 1.0));
  EXPECT_EQ(select("budget", p, with_budget(1.1)), (std::vector<int>{0, 3}));
  EXPECT_EQ(select("budget-exact", p, with_budget(1.1)), (std::vector<int>{0, 3}));
  EXPECT_NEAR(p.measure({0, 3}).pos_max_cm, 1.0, 1e-12);
  // At 0.9 cm neither [0, 2] nor [0, 3] holds: every frame is a key.
  EXPECT_EQ(select("budget", p, with_budget(0.9)), (std::vector<int>{0, 1, 2, 3}));
}

TEST(Budget, CloseToTheExactMinimum) {
  int exact_total = 0, budget_total = 0, worst_gap = 0;
  for (unsigned seed : {31u, 32u}) {
    const Prepared p(cmu_like_clip(56, seed));
    for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
      const auto error = segment_errors(p, interp);
      for (double budget : {0.3, 1.0, 3.0}) {
        const int exact = exact_budget_count(error, budget);
        const int greedy = static_cast<int>(select("budget", p, with_budget(budget, interp)).size());
        EXPECT_GE(greedy, exact) << "nothing beats the exact minimum";
        EXPECT_LE(greedy, exact + 1) << "seed " << seed << " budget " << budget;
        exact_total += exact;
        budget_total += greedy;
        worst_gap = std::max(worst_gap, greedy - exact);
      }
    }
  }
  RecordProperty("exact_total", exact_total);
  RecordProperty("budget_total", budget_total);
  std::cout << "budget vs exact minimum: " << budget_total << " vs " << exact_total << " keys, worst gap " << worst_gap
            << "\n";
}

// ---- Real fixtures (tests/data, provenance in tests/data/README.md) ----

namespace {
motion::Clip real_clip(const char* relative) {
  int first = 0;
  return analysis::analysed_frames(io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/" + relative), false, first);
}

keyframes::Params budget_pct(double pct) {
  keyframes::Params params;
  params.of<keyframes::Budget>().budget = pct;
  params.interpolation = Interpolation::Linear;  // what the references below rebuild with
  return params;
}
}  // namespace

TEST(RealClips, OptimalNeverWorseThanUniform) {
  for (const char* file : {"cmu_mb/05_06.bvh", "cmu_mb/01_01.bvh", "cmu_daz/09_06.bvh"}) {
    const Prepared p(real_clip(file));
    const int frames = p.clip.frames();
    for (double share : {0.02, 0.04, 0.08}) {
      const int k = std::max(3, static_cast<int>(std::lround(share * frames)));
      const std::vector<int> keys = select("optimal", p, with_k(k));
      ASSERT_EQ(static_cast<int>(keys.size()), k) << file;
      expect_valid_keys(keys, frames);
      EXPECT_LE(p.measure(keys).paper_error, p.measure(uniform_keys(frames, k)).paper_error) << file << " K " << k;
    }
  }
}

TEST(RealClips, BudgetMeetsItsToleranceAndTightensMonotonically) {
  for (const char* file : {"cmu_mb/05_06.bvh", "cmu_daz/09_06.bvh", "cmu_asfnames/16_01.bvh"}) {
    const Prepared p(real_clip(file));
    ASSERT_EQ(p.clip.skeleton.unit_to_cm, 0.0) << "BVH declares no unit: the budget is in % of height";
    for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
      int previous = 0;
      for (double pct : {4.0, 2.0, 1.0, 0.5, 0.25}) {
        keyframes::Params params = budget_pct(pct);
        params.interpolation = interp;
        const std::vector<int> keys = select("budget", p, params);
        expect_valid_keys(keys, p.clip.frames());
        EXPECT_LE(p.measure(keys, interp).pos_max_pct, pct) << file << " " << pct;
        EXPECT_GE(static_cast<int>(keys.size()), previous) << file << " " << pct;
        previous = static_cast<int>(keys.size());
      }
    }
  }
}

TEST(RealClips, BudgetCloseToTheExactMinimumOnASlice) {
  const motion::Clip full = real_clip("cmu_mb/05_06.bvh");
  std::vector<int> span;
  for (int t = 300; t < 360; ++t) span.push_back(t);
  const Prepared p(motion::select_frames(full, span));
  // segment_errors reports cm; this clip's unit is unknown, so measure in % of height instead.
  const int frames = p.clip.frames();
  std::vector<std::vector<double>> error(static_cast<std::size_t>(frames),
                                         std::vector<double>(static_cast<std::size_t>(frames), 0.0));
  for (int a = 0; a < frames; ++a)
    for (int b = a + 2; b < frames; ++b) {
      std::vector<int> inner;
      for (int t = a; t <= b; ++t) inner.push_back(t);
      const motion::Clip slice = motion::select_frames(p.clip, inner);
      error[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
          eval::measure(slice, p.positions.middleRows(a, b - a + 1), {0, b - a}, Interpolation::Linear, p.height)
              .pos_max_pct;
    }
  for (double pct : {0.25, 0.5, 1.0, 2.0}) {
    const int exact = exact_budget_count(error, pct);
    const int greedy = static_cast<int>(select("budget", p, budget_pct(pct)).size());
    EXPECT_GE(greedy, exact);
    EXPECT_LE(greedy, exact + 1) << pct;
  }
}

TEST(RealClips, AsfAmcBudgetInCentimetres) {
  // CMU ASF/AMC: the unit is known (length 0.45 → inch / 0.45), bones have 1–3 DOF and axes.
  const Prepared p(io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/09_06-run.amc"));
  ASSERT_NEAR(p.clip.skeleton.unit_to_cm, 2.54 / 0.45, 1e-12);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    int previous = 0;
    for (double cm : {10.0, 5.0, 2.0, 1.0}) {
      const std::vector<int> keys = select("budget", p, with_budget(cm, interp));
      expect_valid_keys(keys, p.clip.frames());
      EXPECT_LE(p.measure(keys, interp).pos_max_cm, cm) << cm;
      EXPECT_GE(static_cast<int>(keys.size()), previous) << cm;
      previous = static_cast<int>(keys.size());
    }
    EXPECT_GT(previous, 2);
  }
  const int k = 8;
  EXPECT_LE(p.measure(select("optimal", p, with_k(k))).paper_error,
            p.measure(uniform_keys(p.clip.frames(), k)).paper_error);
}

// ---- nearopt: the near-optimal selector ----

TEST(Nearopt, ExactlyKSortedUniqueWithBothEnds) {
  const Prepared p(cmu_like_clip(700, 3));
  for (int k : {2, 3, 5, 17, 40, 120, 350, 699, 700, 900}) {
    const std::vector<int> keys = select("nearopt", p, with_k(k));
    ASSERT_EQ(static_cast<int>(keys.size()), std::min(k, 700)) << k;
    expect_valid_keys(keys, 700);
  }
  EXPECT_THROW(select("nearopt", p, with_k(1)), std::invalid_argument);
  EXPECT_THROW(select("nearopt", p, keyframes::Params{}), std::invalid_argument);
}

TEST(Nearopt, PrefixSumCostsAreTheEq2Numerator) {
  const Prepared p(cmu_like_clip(400, 5));
  const keyframes::nearopt::SegmentCosts cost(eval::unwrap_rotation_channels(p.clip), {});
  const std::vector<int> keys = uniform_keys(400, 31);
  const double expected = p.measure(keys).paper_error * 400.0 * p.clip.channels();
  EXPECT_NEAR(keyframes::nearopt::total_cost(cost, keys), expected, 1e-9 * expected);
  EXPECT_EQ(cost(10, 11), 0.0);
}

TEST(Nearopt, FindsTheBreakpointsOfPiecewiseLinearMotion) {
  // Every channel is linear between frames 0, 37, 81, 82, 150, 233, 299: with K = 7 the least
  // error is 0, at exactly those keys, none of them on the coarse grid but 0 and 299.
  const std::vector<int> breaks{0, 37, 81, 82, 150, 233, 299};
  motion::ChannelMatrix v(300, 7);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> value(-60.0, 60.0);
  for (int c = 0; c < 7; ++c) {
    std::vector<double> at;
    for (std::size_t i = 0; i < breaks.size(); ++i) at.push_back(value(rng));
    for (std::size_t i = 1; i < breaks.size(); ++i)
      for (int t = breaks[i - 1]; t <= breaks[i]; ++t)
        v(t, c) = at[i - 1] + (at[i] - at[i - 1]) * (t - breaks[i - 1]) / (breaks[i] - breaks[i - 1]);
  }
  const Prepared p(
      clip({joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zrotation, CK::Xrotation}),
            joint("arm", 0, {0, 5, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("hand", 1, {3, 0, 0}, {})},
           v, 1.0));
  EXPECT_EQ(select("nearopt", p, with_k(7)), breaks);
  EXPECT_NEAR(p.measure(select("optimal", p, with_k(7, 299))).paper_error, 0.0, 1e-18);
}

TEST(Nearopt, WithinTenPercentOfTheBruteForceOptimumOnSmallClips) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (int frames : {9, 14}) {
      const Prepared p(random_small_clip(frames, seed));
      for (int k : {3, 4, 5, 7}) {
        double best = std::numeric_limits<double>::infinity();
        for_each_key_set(frames, k, frames,
                         [&](const std::vector<int>& keys) { best = std::min(best, p.measure(keys).paper_error); });
        const std::vector<int> keys = select("nearopt", p, with_k(k));
        ASSERT_EQ(static_cast<int>(keys.size()), k);
        EXPECT_LE(p.measure(keys).paper_error, 1.10 * best + 1e-12) << "seed " << seed << " T " << frames << " K " << k;
      }
    }
}

TEST(Nearopt, WithinTenPercentOfOptimalOnLongerClips) {
  for (unsigned seed : {21u, 22u, 23u}) {
    const Prepared p(cmu_like_clip(900, seed));
    for (int k : {12, 30, 75}) {
      const double optimal = p.measure(select("optimal", p, with_k(k))).paper_error;
      const double near = p.measure(select("nearopt", p, with_k(k))).paper_error;
      EXPECT_LE(near, 1.10 * optimal) << "seed " << seed << " K " << k;
      EXPECT_LE(near, p.measure(uniform_keys(900, k)).paper_error);
    }
  }
}

TEST(Nearopt, PositionWeightsAreTheLeverArms) {
  // Rest pose (all rotations 0): root → arm 5, root → hand √34, arm → hand 3; three joints.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(4, 7);
  const Prepared p(
      clip({joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zrotation, CK::Xrotation}),
            joint("arm", 0, {0, 5, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("hand", 1, {3, 0, 0}, {})},
           v, 1.0));
  const std::vector<double> w = keyframes::nearopt::position_weights(p.clip.skeleton, p.positions);
  const double unit = (M_PI / 180.0) * (M_PI / 180.0) * (2.0 / 3.0) / 3.0;
  ASSERT_EQ(w.size(), 7u);
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[1], 1.0);
  EXPECT_NEAR(w[2], 59.0 * unit, 1e-15);
  EXPECT_NEAR(w[3], 59.0 * unit, 1e-15);
  for (int c = 4; c < 7; ++c) EXPECT_NEAR(w[static_cast<std::size_t>(c)], 9.0 * unit, 1e-15);
}

TEST(Nearopt, PositionCostTracksTheExactLeastPositionError) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Prepared p(random_small_clip(14, seed));
    for (int k : {4, 6}) {
      double best = std::numeric_limits<double>::infinity();
      for_each_key_set(14, k, 14,
                       [&](const std::vector<int>& keys) { best = std::min(best, p.measure(keys).pos_mean); });
      const std::vector<int> exact =
          keyframes::exact::least_position_error_keys(p.input(), Interpolation::Linear, k, 13);
      EXPECT_NEAR(p.measure(exact).pos_mean, best, 1e-9 * (1.0 + best)) << seed << " " << k;
      keyframes::Params params = with_k(k);
      params.of<keyframes::Nearopt>().position_cost = true;
      const std::vector<int> keys = select("nearopt", p, params);
      ASSERT_EQ(static_cast<int>(keys.size()), k);
      EXPECT_GE(p.measure(keys).pos_mean, best - 1e-12);
    }
  }
}

// ---- budget-exact: the exact minimum ----

TEST(BudgetExact, EqualsBruteForceOnSmallClips) {
  for (unsigned seed = 1; seed <= 5; ++seed)
    for (int frames : {8, 14})
      for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp, Interpolation::Cubic}) {
        const Prepared p(random_small_clip(frames, seed));
        const auto error = segment_errors(p, interp);
        for (double cm : {0.5, 2.0, 5.0, 20.0}) {
          const std::vector<int> keys = select("budget-exact", p, with_budget(cm, interp));
          expect_valid_keys(keys, frames);
          EXPECT_EQ(static_cast<int>(keys.size()), exact_budget_count(error, cm)) << seed << " " << frames << " " << cm;
          EXPECT_LE(p.measure(keys, interp).pos_max_cm, cm);
          EXPECT_GE(select("budget", p, with_budget(cm, interp)).size(), keys.size());
        }
      }
  keyframes::Params unset;
  unset.of<keyframes::BudgetExact>().budget.reset();
  EXPECT_THROW(select("budget-exact", Prepared(random_small_clip(8, 1)), unset), std::invalid_argument);
}

// Under cubic a segment's tangents are fitted to its own frames, so whether a key set keeps the
// tolerance still depends on each segment alone: the shortest path is the fewest keys. Checked
// against every key set of a 14-frame clip (2^12 of them), measured whole.
TEST(BudgetExact, CubicEqualsTheFewestOfEveryKeySet) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const int frames = 14;
    const Prepared p(random_small_clip(frames, seed));
    std::vector<double> worst;  // per key set (bit i: frame i + 1 a key), its pos_max_cm
    for (unsigned mask = 0; mask < (1u << (frames - 2)); ++mask) {
      std::vector<int> keys{0};
      for (int i = 0; i < frames - 2; ++i)
        if (mask & (1u << i)) keys.push_back(i + 1);
      keys.push_back(frames - 1);
      worst.push_back(p.measure(keys, Interpolation::Cubic).pos_max_cm);
    }
    for (double cm : {0.5, 2.0, 5.0, 20.0}) {
      int fewest = frames;
      for (unsigned mask = 0; mask < worst.size(); ++mask)
        if (worst[mask] <= cm) fewest = std::min(fewest, 2 + __builtin_popcount(mask));
      const std::vector<int> keys = select("budget-exact", p, with_budget(cm, Interpolation::Cubic));
      expect_valid_keys(keys, frames);
      EXPECT_EQ(static_cast<int>(keys.size()), fewest) << seed << " " << cm;
      EXPECT_LE(p.measure(keys, Interpolation::Cubic).pos_max_cm, cm);
      const std::vector<int> greedy = select("budget", p, with_budget(cm, Interpolation::Cubic));
      EXPECT_LE(p.measure(greedy, Interpolation::Cubic).pos_max_cm, cm);
      EXPECT_GE(greedy.size(), keys.size());
    }
  }
}
