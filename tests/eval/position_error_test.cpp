// frame_position_error: the sum and max of per-joint distances, four joints at a time, must give
// the bits of one joint at a time (the budget checker's kept tolerance is a reported pos_max).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "eval/position_error.hpp"

using namespace mocapkf;

namespace {

// One joint at a time, distances summed in joint order: the reference the batched code must match.
eval::FrameError one_by_one(const double* a, const double* b, int joints) {
  eval::FrameError e;
  for (int j = 0; j < joints; ++j) {
    const double dx = a[3 * j] - b[3 * j], dy = a[3 * j + 1] - b[3 * j + 1], dz = a[3 * j + 2] - b[3 * j + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    e.sum += d;
    e.max = std::max(e.max, d);
  }
  return e;
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

}  // namespace

TEST(FramePositionError, HandComputedDistancesAcrossAGroupOfFourAndTheTail) {
  // Seven joints: one group of four and a tail of three. Offsets (3, 4, 0) → 5, (0, 0, 2) → 2,
  // (1, 2, 2) → 3, (6, 0, 8) → 10 (the max, in the group's last lane), then 0, (0, 5, 12) → 13
  // (the max, in the tail), (2, 3, 6) → 7.
  const std::vector<double> offsets{3, 4, 0, 0, 0, 2, 1, 2, 2, 6, 0, 8, 0, 0, 0, 0, 5, 12, 2, 3, 6};
  std::vector<double> original(offsets.size()), rebuilt(offsets.size());
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    original[k] = 10.0 * static_cast<double>(k);
    rebuilt[k] = original[k] - offsets[k];
  }
  const eval::FrameError all = eval::frame_position_error(rebuilt.data(), original.data(), 7);
  EXPECT_DOUBLE_EQ(all.sum, 5 + 2 + 3 + 10 + 0 + 13 + 7);
  EXPECT_DOUBLE_EQ(all.max, 13.0);
  const eval::FrameError group = eval::frame_position_error(rebuilt.data(), original.data(), 4);
  EXPECT_DOUBLE_EQ(group.sum, 20.0);
  EXPECT_DOUBLE_EQ(group.max, 10.0);
  const eval::FrameError tail = eval::frame_position_error(rebuilt.data() + 12, original.data() + 12, 3);
  EXPECT_DOUBLE_EQ(tail.sum, 20.0);
  EXPECT_DOUBLE_EQ(tail.max, 13.0);
  EXPECT_EQ(eval::frame_position_error(rebuilt.data(), original.data(), 0).sum, 0.0);
}

TEST(FramePositionError, TheBitsOfOneJointAtATimeForEveryCount) {
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> position(-150.0, 150.0), noise(-3.0, 3.0);
  for (int joints = 1; joints <= 70; ++joints) {
    std::vector<double> original(static_cast<std::size_t>(3 * joints)), rebuilt(original.size());
    for (std::size_t k = 0; k < original.size(); ++k) {
      original[k] = position(random);
      rebuilt[k] = original[k] + noise(random) * std::pow(10.0, static_cast<double>(k % 7) - 3.0);
    }
    const eval::FrameError expected = one_by_one(rebuilt.data(), original.data(), joints);
    const eval::FrameError got = eval::frame_position_error(rebuilt.data(), original.data(), joints);
    EXPECT_TRUE(same_bits(got.sum, expected.sum)) << joints << " joints: " << got.sum << " vs " << expected.sum;
    EXPECT_TRUE(same_bits(got.max, expected.max)) << joints << " joints: " << got.max << " vs " << expected.max;
  }
}

TEST(FramePositionError, ANanDistanceIsNeverTheMaxAndMakesTheSumNan) {
  // As std::max(max, d) one joint at a time: a NaN distance is skipped by the max, kept by the sum.
  std::vector<double> original(15, 0.0), rebuilt(15, 0.0);
  rebuilt[3] = std::numeric_limits<double>::quiet_NaN();  // joint 1
  rebuilt[6] = 4.0;                                       // joint 2 at distance 4
  const eval::FrameError e = eval::frame_position_error(rebuilt.data(), original.data(), 5);
  EXPECT_TRUE(std::isnan(e.sum));
  EXPECT_EQ(e.max, 4.0);
}
