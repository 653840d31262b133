// eval::SegmentErrors, and measure() reusing the errors budget's checker recorded: the same bits
// as FK of the rebuild, for every metric.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/interpolator.hpp"
#include "eval/metrics.hpp"
#include "eval/segment_errors.hpp"
#include "io/load.hpp"
#include "keyframes/methods.hpp"
#include "motion/fk.hpp"

namespace {

using namespace mocapkf;
using eval::FrameError;
using eval::Interpolation;
using eval::SegmentErrors;

TEST(SegmentErrors, ASegmentIsFoundByBothEndsAndKeepsItsFirstRecord) {
  SegmentErrors errors(Interpolation::Linear);
  const FrameError first[2] = {{1.0, 0.5}, {2.0, 1.5}};
  const FrameError second[2] = {{9.0, 9.0}, {9.0, 9.0}};
  errors.record(3, 6, first);
  errors.record(3, 6, second);
  errors.record(4, 5, second);  // no frame between: nothing to keep
  ASSERT_NE(errors.find(3, 6), nullptr);
  EXPECT_EQ(errors.find(3, 6)[0].sum, 1.0);
  EXPECT_EQ(errors.find(3, 6)[1].max, 1.5);
  EXPECT_EQ(errors.find(3, 7), nullptr);
  EXPECT_EQ(errors.find(6, 3), nullptr);
  EXPECT_EQ(errors.find(4, 5), nullptr);
  EXPECT_EQ(errors.segments(), 1u);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_metrics(const eval::Metrics& a, const eval::Metrics& b) {
  EXPECT_EQ(a.k, b.k);
  EXPECT_TRUE(same_bits(a.paper_error, b.paper_error));
  EXPECT_TRUE(same_bits(a.pos_mean, b.pos_mean)) << a.pos_mean << " vs " << b.pos_mean;
  EXPECT_TRUE(same_bits(a.pos_max, b.pos_max)) << a.pos_max << " vs " << b.pos_max;
  EXPECT_TRUE(same_bits(a.pos_p99, b.pos_p99)) << a.pos_p99 << " vs " << b.pos_p99;
  EXPECT_EQ(a.frames_within_1cm, b.frames_within_1cm);
}

struct Fixture {
  motion::Clip clip = io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_mb/05_06.bvh");
  motion::ClipPositions positions = motion::forward_kinematics(clip);
  features::FeatureCurve curve;
  double height = motion::skeleton_height(clip.skeleton);
};

TEST(MeasureWithSegmentErrors, BudgetsRecordedSegmentsGiveTheSameBitsAsFkOfTheRebuild) {
  const Fixture f;
  for (const Interpolation interp :
       {Interpolation::Linear, Interpolation::Raw, Interpolation::Slerp, Interpolation::Cubic}) {
    SCOPED_TRACE(std::string(eval::to_string(interp)));
    SegmentErrors recorded(interp);
    keyframes::SelectionInput input{f.clip, f.positions, f.curve, f.height, nullptr, &recorded};
    keyframes::Params params;
    params.interpolation = interp;
    params.of<keyframes::Budget>().budget = 1.0;  // cm
    const std::vector<int> keys = keyframes::select("budget", input, params);
    ASSERT_GT(keys.size(), 2u);
    // Every segment of budget's answer was verified, so every one is there.
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (keys[i] - keys[i - 1] > 1) {
        EXPECT_NE(recorded.find(keys[i - 1], keys[i]), nullptr) << keys[i - 1];
      }
    const eval::Metrics plain = eval::measure(f.clip, f.positions, keys, interp, f.height);
    const eval::Metrics reused = eval::measure(f.clip, f.positions, keys, interp, f.height, nullptr, &recorded);
    expect_same_metrics(plain, reused);
    // With the clip's key values shared as well (the index's way): under cubic only the keys are
    // left for FK, and their quaternions come from the shared values instead of the rebuild.
    const eval::KeyValues shared(f.clip, interp);
    expect_same_metrics(plain, eval::measure(f.clip, f.positions, keys, interp, f.height, &shared, &recorded));
    EXPECT_LE(reused.pos_max_cm, 1.0);
  }
}

TEST(MeasureWithSegmentErrors, UsesRecordedSegmentsOnlyAndOnlyForTheirInterpolation) {
  const Fixture f;
  const std::vector<int> keys{0, 40, 90, f.clip.frames() - 1};
  const eval::Metrics plain = eval::measure(f.clip, f.positions, keys, Interpolation::Linear, f.height);
  // A record of another segment, or of another interpolation, changes nothing.
  std::vector<FrameError> huge(static_cast<std::size_t>(f.clip.frames()), FrameError{1e6, 1e6});
  SegmentErrors other_segment(Interpolation::Linear);
  other_segment.record(0, 41, huge.data());
  expect_same_metrics(
      plain, eval::measure(f.clip, f.positions, keys, Interpolation::Linear, f.height, nullptr, &other_segment));
  SegmentErrors other_interp(Interpolation::Slerp);
  other_interp.record(40, 90, huge.data());
  expect_same_metrics(
      plain, eval::measure(f.clip, f.positions, keys, Interpolation::Linear, f.height, nullptr, &other_interp));
  // A record of one of its segments is used for exactly that segment's 49 frames.
  SegmentErrors used(Interpolation::Linear);
  used.record(40, 90, huge.data());
  const eval::Metrics m = eval::measure(f.clip, f.positions, keys, Interpolation::Linear, f.height, nullptr, &used);
  EXPECT_EQ(m.pos_max, 1e6);
  // Σ = the plain Σ − those frames' real errors + 49 · 1e6, and their real errors are ≥ 0.
  const double joints = static_cast<double>(f.clip.skeleton.joints.size());
  const double added = 49 * 1e6 / (f.clip.frames() * joints);
  EXPECT_GE(m.pos_mean, added);
  EXPECT_LE(m.pos_mean, added + plain.pos_mean);
  EXPECT_LE(m.frames_within_1cm.value_or(-1), f.clip.frames() - 49);
}

}  // namespace
