// budget's segment check (keyframes/segment_check.*): the order in which a segment's frames are
// checked, which decides how many frames a rejected segment costs.
#include <gtest/gtest.h>

#include "keyframes/segment_check.hpp"
#include "support/eval_clips.hpp"
#include "support/prepared_clip.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

// 17 frames of a still root (cm), but for a 5 cm step in x at `bump`: rebuilt linearly from
// frames 0 and 16, that frame alone is off, by 5 cm.
mocapkf::testing::PreparedClip still_but(int bump) {
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(17, 3);
  v(bump, 0) = 5.0;
  return mocapkf::testing::PreparedClip(clip(
      {joint("Hips", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}), joint("Head", 0, {0, 100, 0}, {})},
      v, 1.0));
}

}  // namespace

TEST(SegmentCheck, ARejectedSegmentStopsAtTheBlockOfItsBadFrame) {
  // Frames go in blocks of four: the middle and quarters of [0, 16] first (8, 4, 12, 2), then the
  // eighths (6, 10, 14, 1), then the odd frames left. The old order (the quarters, then time
  // order: 4, 8, 12, 1 | 2, 3, 5, 6 | 7, 9, 10, 11 | 13, 14, 15) needed 12 frames to find 10 and 15
  // to find 14.
  struct Case {
    int bump;
    long long frames;
  };
  for (const Case c : {Case{8, 4}, Case{2, 4}, Case{10, 8}, Case{14, 8}, Case{3, 12}, Case{15, 15}}) {
    const auto p = still_but(c.bump);
    const keyframes::SelectionInput input = p.input();  // the checker keeps a reference
    keyframes::SegmentChecker checker(input, Interpolation::Linear, 1.0);
    EXPECT_FALSE(checker.feasible(0, 16)) << c.bump;
    EXPECT_EQ(checker.frames_checked(), c.frames) << c.bump;
    // The frame that broke it comes first next time: a segment around it fails at one frame's
    // chain, without a block.
    EXPECT_FALSE(checker.feasible(c.bump - 1, 16)) << c.bump;
    EXPECT_EQ(checker.frames_checked(), c.frames) << c.bump;
    // A feasible segment has every frame between its ends checked.
    EXPECT_TRUE(checker.feasible(0, c.bump - 1)) << c.bump;
    EXPECT_EQ(checker.frames_checked(), c.frames + (c.bump - 2)) << c.bump;
  }
}
