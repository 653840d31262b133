// The packed encodings of the index's browse assets (analysis/pack.hpp, analysis/assets.hpp):
// hand-encoded bytes, exact round trips of poses, the curve's stated quantisation bound.
#include <algorithm>
#include <cmath>
#include <limits>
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

TEST(Pack, QuantiseRoundsAsStdRoundDoes) {
  // std::round's rule (halves away from zero), then the clamp: on every half-way point, its two
  // neighbouring doubles and the integers of a range wider than int16, and on random values.
  auto expected = [](double v) { return static_cast<std::int16_t>(std::clamp(std::round(v), -32767.0, 32767.0)); };
  std::vector<double> values = {0.0,
                                -0.0,
                                0.49999999999999994,
                                -0.49999999999999994,
                                0.5,
                                -0.5,
                                1e300,
                                -1e300,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::denorm_min()};
  for (int k = -33000; k <= 33000; ++k)
    for (const double v : {static_cast<double>(k), k + 0.5}) {
      values.push_back(v);
      values.push_back(std::nextafter(v, -1e9));
      values.push_back(std::nextafter(v, 1e9));
    }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-40000.0, 40000.0);
  for (int i = 0; i < 200000; ++i) values.push_back(any(rng));
  std::size_t wrong = 0;
  for (const double v : values) wrong += analysis::quantise_int16(v) != expected(v);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(analysis::quantise_int16(2.5), 3);
  EXPECT_EQ(analysis::quantise_int16(-2.5), -3);
  EXPECT_EQ(analysis::quantise_int16(std::nextafter(2.5, 0.0)), 2);
  EXPECT_EQ(analysis::quantise_int16(40000.0), 32767);
  EXPECT_EQ(analysis::quantise_int16(-40000.0), -32767);
  EXPECT_EQ(analysis::quantise_int16(std::nan("")), 0);  // a pose whose FK overflowed
}

TEST(Pack, PositionsAreTheGeneralPackingOfTheirDifferences) {
  // pack_positions' own loop against pack_values of values − reference (Linear), over the whole
  // int16 range (the widest residuals, 19 bits) and short inputs of one or two rows.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> any(-32768, 32767);
  for (const std::size_t rows : {0u, 1u, 2u, 3u, 40u})
    for (const std::size_t width : {1u, 3u, 7u}) {
      std::vector<std::int16_t> values(rows * width), reference(rows * width);
      for (std::size_t i = 0; i < values.size(); ++i) {
        values[i] = static_cast<std::int16_t>(i % 5 == 0 ? (i % 2 ? 32767 : -32768) : any(rng));
        reference[i] = static_cast<std::int16_t>(i % 5 == 0 ? (i % 2 ? -32768 : 32767) : any(rng));
      }
      std::vector<std::int64_t> alone(values.begin(), values.end()), difference(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) difference[i] = std::int64_t{values[i]} - reference[i];
      EXPECT_EQ(analysis::pack_positions(values, width),
                analysis::pack_values(alone, width, analysis::Prediction::Linear));
      EXPECT_EQ(analysis::pack_positions(values, width, &reference),
                analysis::pack_values(difference, width, analysis::Prediction::Linear));
      EXPECT_EQ(analysis::unpack_positions(analysis::pack_positions(values, width, &reference), values.size(), width,
                                           &reference),
                values);
    }
}

TEST(Pack, Base64MatchesTheStandardsVectors) {
  // RFC 4648's test vectors: every length of a last partial group.
  const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                    {"f", "Zg=="},
                                                                    {"fo", "Zm8="},
                                                                    {"foo", "Zm9v"},
                                                                    {"foob", "Zm9vYg=="},
                                                                    {"fooba", "Zm9vYmE="},
                                                                    {"foobar", "Zm9vYmFy"}};
  for (const auto& [bytes, text] : vectors) {
    EXPECT_EQ(analysis::encode_base64(bytes), text);
    EXPECT_EQ(analysis::decode_base64(text), bytes);
  }
  std::string all;
  for (int c = 0; c < 256; ++c) all.push_back(static_cast<char>(c));
  EXPECT_EQ(analysis::decode_base64(analysis::encode_base64(all)), all);
  EXPECT_EQ(analysis::encode_base64(std::string("\xff\xfe", 2)), "//4=");
}

}  // namespace
}  // namespace mocapkf
