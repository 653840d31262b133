// The packed encodings of the index's browse assets (analysis/pack.hpp, analysis/assets.hpp):
// hand-encoded bytes, exact round trips of poses, the curve's stated quantisation bound.
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analysis/assets.hpp"
#include "analysis/pack.hpp"

namespace mocapkf {
namespace {

// A skeleton's parents (a chain, a branch, and a joint listed before its parent) and `count`
// poses that drift like motion, with the int16 extremes in the last pose.
struct PoseSet {
  std::vector<int> parents{-1, 0, 1, 4, 0, 4, 2};
  std::vector<std::int16_t> poses;
};

PoseSet drifting_poses(std::size_t count) {
  PoseSet s;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step(-12, 12);
  std::vector<int> at(3 * s.parents.size(), 0);
  for (std::size_t p = 0; p + 1 < count; ++p)
    for (int& v : at) {
      v = std::clamp(v + step(rng), -32768, 32767);
      s.poses.push_back(static_cast<std::int16_t>(v));
    }
  for (std::size_t i = 0; i < at.size(); ++i) s.poses.push_back(static_cast<std::int16_t>(i % 2 ? 32767 : -32768));
  return s;
}

TEST(Pack, ValuesMatchHandEncodedBits) {
  // {3, −3}, previous-value prediction: residuals 3, −6, zigzag 6, 11, a 4-bit block.
  // Bits LSB first: 00100 (width 4), 0110, 1101 → 0xC4 0x16.
  const std::vector<std::int64_t> x{3, -3};
  EXPECT_EQ(analysis::pack_values(x, 1, analysis::Prediction::Previous), std::string("\xC4\x16", 2));
  EXPECT_EQ(analysis::unpack_values(std::string("\xC4\x16", 2), 2, 1, analysis::Prediction::Previous, 10), x);
  EXPECT_THROW(analysis::unpack_values(std::string("\xC4", 1), 2, 1, analysis::Prediction::Previous, 10),
               std::invalid_argument);  // ends early
  EXPECT_THROW(analysis::unpack_values(std::string("\xC4\x16", 2), 2, 1, analysis::Prediction::Previous, 2),
               std::invalid_argument);  // a value beyond the limit
}

TEST(Pack, IntListIsItsLengthThenItsGaps) {
  // {5, 7}: length 2, then residuals 5, 2 → zigzag 10, 4 in a 4-bit block: 0x44 0x09.
  EXPECT_EQ(analysis::pack_int_list({5, 7}), std::string("\x02\x44\x09", 3));
  EXPECT_EQ(analysis::unpack_int_list(std::string("\x02\x44\x09", 3)), (std::vector<int>{5, 7}));
  EXPECT_EQ(analysis::unpack_int_list(analysis::pack_int_list({})), std::vector<int>{});
  std::vector<int> frames;
  for (int f = 0; f < 5000; f += 1 + f % 17) frames.push_back(f);
  frames.push_back(1000000000);  // a gap of 30 bits
  EXPECT_EQ(analysis::unpack_int_list(analysis::pack_int_list(frames)), frames);
  EXPECT_THROW(analysis::unpack_int_list(""), std::invalid_argument);
  EXPECT_THROW(analysis::unpack_int_list(std::string("\x05\x44", 2)), std::invalid_argument);
}

TEST(Pack, PosesRoundTripExactlyUnderEveryCoding) {
  const PoseSet s = drifting_poses(200);
  for (const bool bones : {true, false})
    for (const bool by_value : {true, false})
      for (const auto prediction : {analysis::Prediction::Previous, analysis::Prediction::Linear}) {
        const analysis::PoseCoding coding{bones, prediction, by_value};
        const std::string packed = analysis::pack_poses(s.poses, s.parents, coding);
        EXPECT_EQ(analysis::unpack_poses(packed, 200, s.parents, coding), s.poses) << bones;
        // Drifting by ≤ 12 per pose: under a byte a value, where int16 takes two.
        EXPECT_LT(packed.size(), s.poses.size());
        EXPECT_THROW(analysis::unpack_poses(packed.substr(0, packed.size() / 2), 200, s.parents, coding),
                     std::invalid_argument);
      }
  EXPECT_EQ(analysis::unpack_poses(analysis::pack_poses({}, s.parents), 0, s.parents), std::vector<std::int16_t>{});
}

TEST(Pack, BoneVectorsOfARigidMotionCostOnlyTheRoot) {
  // The skeleton translates rigidly: every bone vector repeats, so only the root's residuals
  // are non-zero and the packed bones are well under half the packed absolute positions.
  const std::vector<int> parents{-1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
  std::vector<std::int16_t> poses;
  for (int p = 0; p < 64; ++p)
    for (int j = 0; j < 16; ++j)
      for (int c = 0; c < 3; ++c) poses.push_back(static_cast<std::int16_t>(37 * p * (c + 1) % 1000 + 100 * j));
  const std::string bones = analysis::pack_poses(poses, parents, {true, analysis::Prediction::Previous, false});
  const std::string absolute = analysis::pack_poses(poses, parents, {false, analysis::Prediction::Previous, false});
  EXPECT_EQ(analysis::unpack_poses(bones, 64, parents, {true, analysis::Prediction::Previous, false}), poses);
  EXPECT_LT(bones.size(), absolute.size() / 2);  // a third of the blocks hold a root residual
}

TEST(Pack, CurveComesBackWithinHalfItsStep) {
  std::vector<float> curve;
  for (int i = 0; i < 700; ++i) curve.push_back(static_cast<float>(0.8 * std::sin(i * 0.05) + 0.1 * std::cos(i * 0.7)));
  const double step = analysis::kCurveStep;
  const std::vector<float> back = analysis::unpack_curve(analysis::pack_curve(curve), curve.size());
  ASSERT_EQ(back.size(), curve.size());
  double worst = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) worst = std::max(worst, std::abs(double(back[i]) - curve[i]));
  EXPECT_LE(worst, step / 2 + 1e-7);  // half a step, plus float rounding of values below 1
  EXPECT_GT(worst, 0.0);              // quantised, not stored as it is
  EXPECT_EQ(analysis::unpack_curve(analysis::pack_curve({0.0f, 0.0f}), 2), (std::vector<float>{0.0f, 0.0f}));
  EXPECT_TRUE(analysis::unpack_curve(analysis::pack_curve({}), 0).empty());
  // 4 decimals come back as the float nearest to them, and out-of-range values are clamped.
  EXPECT_EQ(analysis::unpack_curve(analysis::pack_curve({0.1234f, -2.5f, 1e9f}), 3),
            (std::vector<float>{0.1234f, -2.5f, static_cast<float>(analysis::kCurveLimit)}));
  EXPECT_THROW(analysis::unpack_curve("", 2), std::invalid_argument);
}

}  // namespace
}  // namespace mocapkf
