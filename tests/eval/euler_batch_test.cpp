// The batch Euler conversion (eval/euler_batch.hpp) against the one-rotation functions it must
// match bit for bit, and a cubic rebuild (which converts every frame at once) against the
// interpolator's frame-by-frame values.
#include "eval/euler_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "eval/reconstruct.hpp"
#include "motion/rotation.hpp"
#include "support/eval_clips.hpp"

namespace mocapkf {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Quaternions (x, y, z, w) of every kind the rebuild meets: random unit ones, slightly off unit
// (a curve's normalised value), both signs, the gimbal lock of `order` exactly and nearly, axis
// rotations with exact zeros and negative zeros, half turns, and a zero quaternion.
std::vector<std::array<double, 4>> test_quaternions(motion::EulerOrder order, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(-3.2, 3.2), off(-1e-9, 1e-9);
  std::vector<std::array<double, 4>> out;
  auto push = [&](const Eigen::Quaterniond& q, double scale) {
    out.push_back({scale * q.x(), scale * q.y(), scale * q.z(), scale * q.w()});
  };
  const bool proper = order.axes[0] == order.axes[2];
  for (int n = 0; n < 600; ++n) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    push(q, n % 3 == 0 ? 1.0 + off(rng) : 1.0);
    // The middle angle at (or within rounding of) the lock: ±90° (Tait-Bryan), 0 or 180° (proper).
    const double locked = proper ? (n % 2 == 0 ? 0.0 : motion::kPi) : (n % 2 == 0 ? 0.5 : -0.5) * motion::kPi;
    const double middle = locked + (n % 4 < 2 ? 0.0 : 1e-7 * off(rng));
    push(motion::euler_to_quaternion(Eigen::Vector3d(angle(rng), middle, angle(rng)), order), n % 5 == 0 ? -1.0 : 1.0);
  }
  for (const double s : {0.0, -0.0, 1.0, -1.0, std::sqrt(0.5), -std::sqrt(0.5)})
    for (int axis = 0; axis < 4; ++axis) {
      std::array<double, 4> q{-0.0, 0.0, -0.0, 0.0};
      q[static_cast<std::size_t>(axis)] = s;
      q[static_cast<std::size_t>((axis + 1) % 4)] = s == 0.0 ? 1.0 : std::sqrt(1.0 - s * s);
      out.push_back(q);
    }
  out.push_back({0.0, 0.0, 0.0, 0.0});
  return out;
}

TEST(EulerBatch, QuaternionsToEulerGiveTheOneByOneBits) {
  for (const motion::EulerOrder& order : motion::all_euler_orders()) {
    const std::vector<std::array<double, 4>> qs = test_quaternions(order, 5);
    const std::size_t n = qs.size();
    std::vector<double> x(n), y(n), z(n), w(n), a0(n), a1(n), a2(n), scratch(2 * n);
    for (std::size_t t = 0; t < n; ++t) {
      x[t] = qs[t][0];
      y[t] = qs[t][1];
      z[t] = qs[t][2];
      w[t] = qs[t][3];
    }
    eval::quaternions_to_euler_fast(order, n, x.data(), y.data(), z.data(), w.data(), a0.data(), a1.data(), a2.data(),
                                    scratch.data());
    int differ = 0, locked = 0;
    for (std::size_t t = 0; t < n; ++t) {
      const Eigen::Vector3d want = eval::quaternion_to_euler_fast(qs[t].data(), order);
      const bool same = same_bits(a0[t], want[0]) && same_bits(a1[t], want[1]) && same_bits(a2[t], want[2]);
      if (!same && ++differ <= 5)
        ADD_FAILURE() << motion::to_string(order) << " rotation " << t << ": (" << a0[t] << ", " << a1[t] << ", "
                      << a2[t] << ") against (" << want[0] << ", " << want[1] << ", " << want[2] << ")";
      locked += want[2] == 0.0 && std::signbit(want[2]) == false && qs[t][3] != 0.0 && t % 2 == 1;
    }
    EXPECT_EQ(differ, 0) << motion::to_string(order);
    EXPECT_GT(locked, 100) << "gimbal-locked rotations must be among them, " << motion::to_string(order);
  }
}

TEST(EulerBatch, NearestTriplesPickAsTheRebuildDoes) {
  // The triple nearest each estimate, by hand: (10°, 20°, 30°) near (370, 20, −330) is
  // (370, 20, 30 − 360); near the second triple's (190, 160, 210) it is that one; a half-turn tie
  // keeps the estimate's side as std::round does.
  const double r = motion::kPi / 180.0;
  const std::vector<double> a0{10 * r, 10 * r, 10 * r}, a1{20 * r, 20 * r, 20 * r}, a2{30 * r, 30 * r, 30 * r};
  std::vector<double> e0{370.0, 190.0, 10.0}, e1{20.0, 160.0, 20.0}, e2{-330.0, 210.0, 210.0};
  eval::nearest_euler_triples(false, 3, a0.data(), a1.data(), a2.data(), e0.data(), e1.data(), e2.data());
  EXPECT_NEAR(e0[0], 370.0, 1e-12);
  EXPECT_NEAR(e1[0], 20.0, 1e-12);
  EXPECT_NEAR(e2[0], -330.0, 1e-12);
  EXPECT_NEAR(e0[1], 190.0, 1e-12);
  EXPECT_NEAR(e1[1], 160.0, 1e-12);
  EXPECT_NEAR(e2[1], 210.0, 1e-12);
  // (10, 20, 30) is 180° from 210 in its last angle: distance 180² > 90², so the second triple
  // (190, 160, 210) is tried, at distance 180² + 140² + 0: farther, the first stays (30 + 360·round(0.5) = 390).
  EXPECT_NEAR(e0[2], 10.0, 1e-12);
  EXPECT_NEAR(e1[2], 20.0, 1e-12);
  EXPECT_NEAR(e2[2], 390.0, 1e-12);
  // Proper orders' second triple negates the middle angle.
  std::vector<double> p0{190.0}, p1{-20.0}, p2{210.0};
  eval::nearest_euler_triples(true, 1, a0.data(), a1.data(), a2.data(), p0.data(), p1.data(), p2.data());
  EXPECT_NEAR(p0[0], 190.0, 1e-12);
  EXPECT_NEAR(p1[0], -20.0, 1e-12);
  EXPECT_NEAR(p2[0], 210.0, 1e-12);
}

TEST(EulerBatch, CubicRebuildGivesTheFrameByFrameBits) {
  // reconstruct converts every frame's quaternions at once; frame(t, out) converts one: the same
  // bits in every channel of every frame, with and without the quaternions asked for, on a CMU
  // body with a root yaw near ±180° and on every Euler order.
  std::vector<motion::Clip> clips{testing::cmu_like_clip(700, 3)};
  {
    using CK = motion::ChannelKind;
    std::vector<motion::Joint> joints{
        testing::joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition})};
    for (const motion::EulerOrder& order : motion::all_euler_orders()) {
      auto channel = [](motion::Axis a) {
        return static_cast<CK>(static_cast<int>(CK::Xrotation) + static_cast<int>(a));
      };
      joints.push_back(testing::joint(motion::to_string(order), static_cast<int>(joints.size()) - 1, {0, 3, 0},
                                      {channel(order.axes[0]), channel(order.axes[1]), channel(order.axes[2])}));
    }
    joints.push_back(testing::joint("end", static_cast<int>(joints.size()) - 1, {0, 3, 0}, {}));
    const int frames = 500;
    motion::ChannelMatrix v(frames, 3 + 36);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> phase(0.0, 6.28), speed(0.01, 0.2);
    for (int c = 0; c < v.cols(); ++c) {
      const double p = phase(rng), f = speed(rng);
      // Middle channels of some joints pass through the lock (±90° or 0°/180°).
      const double amplitude = c % 3 == 1 ? 100.0 : 200.0;
      for (int t = 0; t < frames; ++t) v(t, c) = amplitude * std::sin(f * t + p) + (c % 7 == 0 ? 90.0 : 0.0);
    }
    clips.push_back(testing::clip(std::move(joints), std::move(v), 1.0));
  }
  for (const motion::Clip& clip : clips) {
    std::vector<int> keys{0};
    std::mt19937 rng(21);
    std::uniform_int_distribution<int> gap(1, 30);
    while (keys.back() < clip.frames() - 1) keys.push_back(std::min(clip.frames() - 1, keys.back() + gap(rng)));
    motion::ChannelMatrix quaternions;
    const motion::ChannelMatrix rebuilt = eval::reconstruct(clip, keys, eval::Interpolation::Cubic);
    const motion::ChannelMatrix with = eval::reconstruct(clip, keys, eval::Interpolation::Cubic, nullptr, &quaternions);
    eval::Interpolator one(clip, eval::Interpolation::Cubic);
    std::vector<double> row(static_cast<std::size_t>(clip.channels()));
    std::vector<double> q(static_cast<std::size_t>(one.rotations().cols()));
    int differ = 0, compared = 0;
    for (std::size_t i = 1; i < keys.size(); ++i) {
      one.set_segment(keys[i - 1], keys[i]);
      for (int t = keys[i - 1] + 1; t < keys[i]; ++t) {
        one.frame(t, row.data(), q.data(), true);
        for (Eigen::Index c = 0; c < rebuilt.cols(); ++c) {
          ++compared;
          if ((!same_bits(rebuilt(t, c), row[static_cast<std::size_t>(c)]) ||
               !same_bits(with(t, c), row[static_cast<std::size_t>(c)])) &&
              ++differ <= 5)
            ADD_FAILURE() << "frame " << t << " channel " << c << ": " << rebuilt(t, c) << " against "
                          << row[static_cast<std::size_t>(c)];
        }
        for (std::size_t k = 0; k < q.size(); ++k)
          if (!same_bits(quaternions(t, static_cast<Eigen::Index>(k)), q[k]) && ++differ <= 5)
            ADD_FAILURE() << "frame " << t << " quaternion component " << k;
      }
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(compared, 10000);
    for (const int key : keys)
      for (Eigen::Index c = 0; c < rebuilt.cols(); ++c) EXPECT_EQ(rebuilt(key, c), one.unwrapped()(key, c));
  }
}

}  // namespace
}  // namespace mocapkf
