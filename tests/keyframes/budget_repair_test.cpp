// budget's repair of its greedy key set (keyframes/budget_repair.*): where greedy reach keeps more
// keys than the exact minimum, the repaired answer has the exact minimum's count; it never adds
// a key, and every answer keeps the tolerance.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "io/load.hpp"
#include "keyframes/budget_repair.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/methods.hpp"
#include "support/eval_clips.hpp"
#include "support/prepared_clip.hpp"

using namespace mocapkf;
using eval::Interpolation;
using keyframes::repair_keys;
using keyframes::RepairLimits;
using mocapkf::testing::clip;
using mocapkf::testing::cmu_like_clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

using Prepared = mocapkf::testing::PreparedClip;

keyframes::Params with_budget(double budget, Interpolation interp) {
  keyframes::Params params;
  params.of<keyframes::Budget>().budget = budget;
  params.of<keyframes::BudgetExact>().budget = budget;
  params.interpolation = interp;
  return params;
}

std::vector<int> all_frames(int frames) {
  std::vector<int> keys;
  for (int t = 0; t < frames; ++t) keys.push_back(t);
  return keys;
}

Prepared tests_data_clip(const char* relative) {
  int first = 0;
  return Prepared(
      analysis::analysed_frames(io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/" + relative), false, first));
}

}  // namespace

TEST(BudgetRepair, FindsTheKeyGreedyMissesBeyondAnInfeasibleRun) {
  // The root zigzags 0.9 cm either side of x = 0 and comes back at frame 6. Rebuilt linearly from
  // frame 0, every end 2…5 leaves a frame 1.1–1.5 cm off (so greedy's reach from 0 is frame 1,
  // and its slack of two lengths does not get past 3), while the end 6 leaves each frame 0.9 cm
  // off: at 1 cm the exact minimum is the two ends, and greedy alone keeps every frame.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(7, 3);
  for (int t = 1; t <= 5; ++t) v(t, 0) = t % 2 ? 0.9 : -0.9;
  const Prepared p(clip(
      {joint("Hips", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}), joint("Head", 0, {0, 100, 0}, {})},
      v, 1.0));
  const keyframes::Params params = with_budget(1.0, Interpolation::Linear);
  std::vector<int> span{0};
  for (int b = 1; b <= 6; ++b) {
    span.push_back(b);
    const Prepared first(motion::select_frames(p.clip, span));  // frames 0 … b
    if (b >= 2 && b <= 5) {
      EXPECT_GT(first.measure({0, b}).pos_max_cm, 1.0) << "end " << b;
    }
  }
  EXPECT_NEAR(p.measure({0, 6}).pos_max_cm, 0.9, 1e-12);
  EXPECT_EQ(keyframes::select("budget-exact", p.input(), params), (std::vector<int>{0, 6}));
  EXPECT_EQ(keyframes::select("budget", p.input(), params), (std::vector<int>{0, 6}));
  EXPECT_EQ(repair_keys(p.input(), Interpolation::Linear, 1.0, all_frames(7)), (std::vector<int>{0, 6}));
  // Outside the limits the greedy set comes back as it is.
  EXPECT_EQ(repair_keys(p.input(), Interpolation::Linear, 1.0, all_frames(7), RepairLimits{0, 3000, 16, 0, 3}),
            all_frames(7));
}

TEST(BudgetRepair, ReachesTheExactMinimumOnRealClipsWhereGreedyMissedIt) {
  // Greedy alone kept 16 keys on 09_06 at 0.5 % of height (the exact minimum 15) and 27 on 16_01
  // at 0.5 cm (25): one key too many is 6.7 %, two 8 %. The first has few keys (the search over
  // every frame), the second more (the search near greedy's keys).
  struct Case {
    const char* file;
    double tolerance;
    std::size_t exact;
  };
  for (const Case& c : {Case{"cmu_daz/09_06.bvh", 0.5, 15}, Case{"cmu_asfnames/16_01.bvh", 0.5, 25}}) {
    const Prepared p = tests_data_clip(c.file);
    const keyframes::Params params = with_budget(c.tolerance, Interpolation::Cubic);
    const std::vector<int> exact = keyframes::select("budget-exact", p.input(), params);
    ASSERT_EQ(exact.size(), c.exact) << c.file;
    const std::vector<int> keys = keyframes::select("budget", p.input(), params);
    EXPECT_EQ(keys.size(), exact.size()) << c.file;
    EXPECT_LE(p.worst(keys, Interpolation::Cubic), c.tolerance) << c.file;
    EXPECT_EQ(keys.front(), 0);
    EXPECT_EQ(keys.back(), p.clip.frames() - 1);
  }
}

TEST(BudgetRepair, NeverAddsKeysAndKeepsTheTolerance) {
  // By both searches, from every-frame sets (any tolerance accepts them), from the exact minimum
  // (nothing beats it) and from budget's answer: never more keys, the set unchanged unless it
  // has fewer, the tolerance kept.
  const RepairLimits every_frame{1000, 3000, 16, 0, 3}, near_greedy{0, 3000, 16, 1000, 3};
  for (unsigned seed : {41u, 42u}) {
    const Prepared p(cmu_like_clip(90, seed));
    const int frames = p.clip.frames();
    for (Interpolation interp : {Interpolation::Linear, Interpolation::Cubic})
      for (double cm : {0.5, 2.0, 8.0}) {
        const std::vector<int> exact = keyframes::exact::fewest_keys(p.input(), interp, cm);
        const std::vector<int> budget = keyframes::select("budget", p.input(), with_budget(cm, interp));
        EXPECT_LE(p.worst(budget, interp), cm) << seed << " " << cm;
        EXPECT_GE(budget.size(), exact.size());
        for (const RepairLimits& limits : {every_frame, near_greedy})
          for (const std::vector<int>& given : {all_frames(frames), exact, budget}) {
            const std::vector<int> keys = repair_keys(p.input(), interp, cm, given, limits);
            EXPECT_LE(p.worst(keys, interp), cm) << seed << " " << cm;
            EXPECT_GE(keys.size(), exact.size()) << seed << " " << cm;
            if (keys != given) {
              EXPECT_LT(keys.size(), given.size()) << seed << " " << cm;
            }
          }
        EXPECT_LT(repair_keys(p.input(), interp, cm, all_frames(frames), every_frame).size(),
                  static_cast<std::size_t>(frames))
            << seed << " " << cm;
      }
  }
}
