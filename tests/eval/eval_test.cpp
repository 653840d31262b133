// Reconstruction and metrics, against answers worked out by hand on hand-made clips, and on fixtures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/analyse.hpp"
#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "eval/metrics.hpp"
#include "eval/reconstruct.hpp"
#include "io/bvh.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"
#include "support/eval_clips.hpp"

using namespace mocapkf;
using eval::Interpolation;
using mocapkf::testing::clip;
using mocapkf::testing::cmu_like_clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

namespace {

std::vector<int> all_frames(int frames) {
  std::vector<int> k(static_cast<std::size_t>(frames));
  for (int t = 0; t < frames; ++t) k[static_cast<std::size_t>(t)] = t;
  return k;
}

// One root joint with the given channels and an end site 10 units up.
motion::Clip single_joint(std::vector<CK> channels, motion::ChannelMatrix values) {
  return clip({joint("root", -1, {0, 0, 0}, std::move(channels)), joint("tip", 0, {0, 10, 0}, {})}, std::move(values));
}

}  // namespace

TEST(Angles, WrapAndUnwrap) {
  EXPECT_DOUBLE_EQ(eval::wrap_degrees(180.0), 180.0);
  EXPECT_DOUBLE_EQ(eval::wrap_degrees(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(eval::wrap_degrees(181.0), -179.0);
  EXPECT_DOUBLE_EQ(eval::wrap_degrees(-358.0), 2.0);
  EXPECT_DOUBLE_EQ(eval::wrap_degrees(725.0), 5.0);

  motion::ChannelMatrix v(5, 2);
  // Zrotation goes 170 → 179 → −179 (= 181) → −20 (= 340: a step of +159) → 170 (= 530: +190 is −170, so 170).
  v << 170, 170, 179, 179, -179, -179, -20, -20, 170, 170;
  const motion::Clip c = single_joint({CK::Xposition, CK::Zrotation}, v);
  const motion::ChannelMatrix u = eval::unwrap_rotation_channels(c);
  const std::vector<double> expected{170, 179, 181, 340, 170};
  for (int t = 0; t < 5; ++t) {
    EXPECT_DOUBLE_EQ(u(t, 0), v(t, 0)) << "position channels are never unwrapped, frame " << t;
    EXPECT_DOUBLE_EQ(u(t, 1), expected[static_cast<std::size_t>(t)]) << "frame " << t;
  }
}

// atan2_fast against libm on every quadrant, the axes, signed zeros and extreme ratios: within
// 4 ulp of the angle (the rebuilt frames' Euler angles depend on it).
TEST(Angles, Atan2FastAgreesWithLibm) {
  const double pi = motion::kPi;
  EXPECT_EQ(eval::atan2_fast(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(eval::atan2_fast(0.0, -1.0), pi);
  EXPECT_DOUBLE_EQ(eval::atan2_fast(-0.0, -1.0), -pi);
  EXPECT_TRUE(std::signbit(eval::atan2_fast(-0.0, 1.0)));
  EXPECT_DOUBLE_EQ(eval::atan2_fast(1.0, 0.0), pi / 2);
  EXPECT_DOUBLE_EQ(eval::atan2_fast(-1.0, 0.0), -pi / 2);
  EXPECT_DOUBLE_EQ(eval::atan2_fast(1.0, -0.0), pi / 2);
  EXPECT_EQ(eval::atan2_fast(0.0, 0.0), 0.0);
  double worst = 0.0;
  auto check = [&](double y, double x) {
    const double expected = std::atan2(y, x);
    const double got = eval::atan2_fast(y, x);
    const double ulp = std::nextafter(std::abs(expected), 10.0) - std::abs(expected);
    worst = std::max(worst, std::abs(got - expected) / ulp);
    EXPECT_LE(std::abs(got - expected), 4.0 * ulp) << "atan2(" << y << ", " << x << ")";
  };
  for (int i = -2000; i <= 2000; ++i) {
    const double angle = pi * i / 2000.0;
    check(std::sin(angle), std::cos(angle));
    check(3.5 * std::sin(angle), 3.5 * std::cos(angle));
  }
  // Around the reduction's switch (0.66) and the swap (1), and far from both.
  for (const double t : {0.66, std::nextafter(0.66, 1.0), std::nextafter(0.66, 0.0), 1.0, std::nextafter(1.0, 2.0),
                         1e-8, 1e-300, 1e8, 1e300})
    for (const double sy : {1.0, -1.0})
      for (const double sx : {1.0, -1.0}) {
        check(sy * t, sx);
        check(sy, sx * t);
      }
  EXPECT_LT(worst, 4.0);
}

// The Euler angles of a unit quaternion, for every order, within 1e-14 rad (6e-13 degrees) of
// motion::quaternion_to_euler, gimbal lock included.
TEST(Angles, QuaternionToEulerFastAgreesWithMotion) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-motion::kPi, motion::kPi);
  for (const motion::EulerOrder& order : motion::all_euler_orders()) {
    const bool proper = order.axes[0] == order.axes[2];
    for (int n = 0; n < 3000; ++n) {
      Eigen::Vector3d a(angle(random), angle(random) / (proper ? 1.0 : 2.0), angle(random));
      if (n % 500 == 0) a[1] = proper ? 0.0 : motion::kPi / 2;  // gimbal lock
      Eigen::Quaterniond q = motion::euler_to_quaternion(a, order);
      if (n % 2 == 1) q.coeffs() = -q.coeffs();  // the other sign of the same rotation
      const Eigen::Vector3d expected = motion::quaternion_to_euler(q, order);
      const Eigen::Vector3d got = eval::quaternion_to_euler_fast(q.coeffs().data(), order);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(got[i], expected[i], 1e-14) << motion::to_string(order) << " sample " << n << " angle " << i;
    }
  }
}

TEST(Reconstruct, EveryFrameAKeyIsExact) {
  const motion::Clip c = cmu_like_clip(60, 1);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    const motion::ChannelMatrix r = eval::reconstruct(c, all_frames(60), interp);
    ASSERT_EQ(r.rows(), 60);
    ASSERT_EQ(r.cols(), 96);
    // Rows come back unwrapped: equal to the file's values up to whole turns.
    for (int t = 0; t < 60; ++t)
      for (int ch = 0; ch < 96; ++ch) {
        const double d = r(t, ch) - c.values(t, ch);
        EXPECT_DOUBLE_EQ(d - 360.0 * std::round(d / 360.0), 0.0) << t << "," << ch;
      }
    const eval::Metrics m = eval::measure(c, motion::forward_kinematics(c), all_frames(60), interp, 30.0);
    EXPECT_EQ(m.paper_error, 0.0);
    EXPECT_EQ(m.pos_max, 0.0);
    EXPECT_DOUBLE_EQ(m.ratio_pct, 100.0);
  }
}

TEST(Reconstruct, LinearByHand) {
  motion::ChannelMatrix v(6, 2);
  v << 0, 10,  //
      9, 0,    //
      9, 0,    //
      6, 40,   //
      9, 0,    //
      12, 20;
  const motion::Clip c = single_joint({CK::Xposition, CK::Zrotation}, v);
  const std::vector<int> keys{0, 3, 5};
  const motion::ChannelMatrix r = eval::reconstruct(c, keys, Interpolation::Linear);
  // x: 0 → 6 over three frames, then 6 → 12 over two; z: 10 → 40, then 40 → 20.
  const double x[6] = {0, 2, 4, 6, 9, 12};
  const double z[6] = {10, 20, 30, 40, 30, 20};
  for (int t = 0; t < 6; ++t) {
    EXPECT_NEAR(r(t, 0), x[t], 1e-12) << t;
    EXPECT_NEAR(r(t, 1), z[t], 1e-12) << t;
  }
  // Squared errors: x 7², 5², 0; z 20², 30², 30² → 2274 over T · C = 12 values.
  EXPECT_NEAR(eval::paper_error(c, r), 2274.0 / 12.0, 1e-9);
}

TEST(Reconstruct, LinearUnwrapsAcrossPlusMinus180) {
  motion::ChannelMatrix v(4, 1);
  v << 170, 179, -179, -170;
  const motion::Clip c = single_joint({CK::Zrotation}, v);
  const motion::ChannelMatrix r = eval::reconstruct(c, {0, 3}, Interpolation::Linear);
  // 170 → 190 (not 170 → −170 through 0): 176.67, 183.33.
  EXPECT_NEAR(r(1, 0), 170.0 + 20.0 / 3.0, 1e-12);
  EXPECT_NEAR(eval::wrap_degrees(r(2, 0)), -180.0 + 10.0 / 3.0, 1e-12);
  // Errors −7/3 and +7/3 degrees.
  EXPECT_NEAR(eval::paper_error(c, r), 2.0 * (49.0 / 9.0) / 4.0, 1e-12);
}

TEST(Reconstruct, SharedKeyValuesGiveTheSameBitsAndAreUsedOnlyForTheirInterpolation) {
  motion::ChannelMatrix v(4, 1);
  v << 170, 179, -179, -170;
  const motion::Clip c = single_joint({CK::Zrotation}, v);
  const eval::KeyValues linear(c, Interpolation::Linear);
  EXPECT_EQ(linear.values(2, 0), 181.0) << "unwrapped";
  EXPECT_EQ(eval::KeyValues(c, Interpolation::Raw).values(2, 0), -179.0) << "as stored";
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp, Interpolation::Raw}) {
    const motion::ChannelMatrix own = eval::reconstruct(c, {0, 3}, interp);
    // Linear's values handed to any interpolation: used only by Linear (the others make their own).
    const motion::ChannelMatrix shared = eval::reconstruct(c, {0, 3}, interp, &linear);
    for (int t = 0; t < 4; ++t) EXPECT_EQ(shared(t, 0), own(t, 0)) << eval::to_string(interp) << " frame " << t;
    const eval::Interpolator interpolator(c, interp, &linear);
    EXPECT_EQ(&interpolator.unwrapped() == &linear.values, interp == Interpolation::Linear) << eval::to_string(interp);
  }
  // The raw rebuild sweeps the long way (170 → −170 through 0), so the check above can fail.
  EXPECT_NE(eval::reconstruct(c, {0, 3}, Interpolation::Raw)(1, 0),
            eval::reconstruct(c, {0, 3}, Interpolation::Linear)(1, 0));
}

TEST(Reconstruct, SlerpHalfOfA90DegreeTurnIs45) {
  for (int axis = 0; axis < 3; ++axis) {
    motion::ChannelMatrix v = motion::ChannelMatrix::Zero(3, 3);
    v(1, 0) = 7;  // frame 1 is not a key: whatever it holds is replaced
    v(2, axis) = 90;
    const motion::Clip c = single_joint({CK::Zrotation, CK::Xrotation, CK::Yrotation}, v);
    const motion::ChannelMatrix r = eval::reconstruct(c, {0, 2}, Interpolation::Slerp);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(r(1, ch), ch == axis ? 45.0 : 0.0, 1e-9) << "axis " << axis << " ch " << ch;
  }
}

TEST(Reconstruct, SlerpFollowsTheGeodesicAndLinearDoesNot) {
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(3, 3);
  v.row(2) << 90, 60, 30;
  const motion::Clip c = single_joint({CK::Zrotation, CK::Xrotation, CK::Yrotation}, v);
  const motion::EulerOrder zxy{{motion::Axis::Z, motion::Axis::X, motion::Axis::Y}};
  auto quat = [&](const motion::ChannelMatrix& m, int t) {
    return motion::euler_to_quaternion(
        Eigen::Vector3d(motion::deg_to_rad(m(t, 0)), motion::deg_to_rad(m(t, 1)), motion::deg_to_rad(m(t, 2))), zxy);
  };
  const double total = motion::quaternion_angle(quat(v, 0), quat(v, 2));
  const motion::ChannelMatrix s = eval::reconstruct(c, {0, 2}, Interpolation::Slerp);
  // The midpoint of a geodesic is half the angle from either end.
  EXPECT_NEAR(motion::quaternion_angle(quat(v, 0), quat(s, 1)), total / 2.0, 1e-9);
  EXPECT_NEAR(motion::quaternion_angle(quat(s, 1), quat(v, 2)), total / 2.0, 1e-9);
  const motion::ChannelMatrix l = eval::reconstruct(c, {0, 2}, Interpolation::Linear);
  EXPECT_NEAR(l(1, 0), 45.0, 1e-12);
  EXPECT_GT(std::abs(motion::quaternion_angle(quat(v, 0), quat(l, 1)) - total / 2.0), 1e-3);
}

TEST(Reconstruct, SlerpKeepsCurvesOnTheFilesBranch) {
  // Across ±180°: 170 → −170 is a 20° turn through 180, and the midpoint is written 180, not −180.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(3, 3);
  v(0, 0) = 170;
  v(2, 0) = -170;
  motion::ChannelMatrix r =
      eval::reconstruct(single_joint({CK::Zrotation, CK::Xrotation, CK::Yrotation}, v), {0, 2}, Interpolation::Slerp);
  EXPECT_NEAR(r(1, 0), 180.0, 1e-9);
  EXPECT_NEAR(r(1, 1), 0.0, 1e-9);
  EXPECT_NEAR(r(1, 2), 0.0, 1e-9);
  // A middle angle past 90° (100° → 140° about X): Euler extraction returns (180, 60, 180); the
  // equivalent triple nearest the file's curves is (0, 120, 0).
  v = motion::ChannelMatrix::Zero(3, 3);
  v(0, 1) = 100;
  v(2, 1) = 140;
  r = eval::reconstruct(single_joint({CK::Zrotation, CK::Xrotation, CK::Yrotation}, v), {0, 2}, Interpolation::Slerp);
  EXPECT_NEAR(r(1, 0), 0.0, 1e-9);
  EXPECT_NEAR(r(1, 1), 120.0, 1e-9);
  EXPECT_NEAR(r(1, 2), 0.0, 1e-9);
}

TEST(Reconstruct, SlerpLeavesPositionsAndPartialJointsLinear) {
  // Root: 3 positions; child: 2 rotations only (X, Y) → both linear.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(3, 5);
  v.row(2) << 4, 8, -2, 90, 90;
  const motion::Clip c =
      clip({joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}),
            joint("a", 0, {0, 1, 0}, {CK::Xrotation, CK::Yrotation}), joint("tip", 1, {0, 1, 0}, {})},
           v);
  const motion::ChannelMatrix r = eval::reconstruct(c, {0, 2}, Interpolation::Slerp);
  const double expected[5] = {2, 4, -1, 45, 45};
  for (int ch = 0; ch < 5; ++ch) EXPECT_NEAR(r(1, ch), expected[ch], 1e-12) << ch;
}

TEST(Metrics, PaperErrorOfKnownPerturbations) {
  const motion::Clip c = cmu_like_clip(20, 2);
  const double n = 20.0 * 96.0;
  motion::ChannelMatrix p = c.values;
  p(7, 40) += 3.0;  // a rotation channel off by 3°
  EXPECT_NEAR(eval::paper_error(c, p), 9.0 / n, 1e-12);
  p = c.values;
  p(7, 1) += 3.0;  // the root's Y position off by 3 units
  EXPECT_NEAR(eval::paper_error(c, p), 9.0 / n, 1e-12);
  p = c.values;
  p(4, 10) += 358.0;  // a rotation off by 358° is 2° the other way
  EXPECT_NEAR(eval::paper_error(c, p), 4.0 / n, 1e-9);
  p = c.values;
  p(4, 0) += 361.0;  // positions are never wrapped
  EXPECT_NEAR(eval::paper_error(c, p), 361.0 * 361.0 / n, 1e-6);
  EXPECT_THROW(eval::paper_error(c, p.topRows(19)), std::invalid_argument);
}

TEST(Metrics, RootPositionPerturbationMovesEveryJoint) {
  // Root (6 channels) at the origin, child 10 up (rotated 30° about Z in every frame), tip 5 above
  // the child: rest height 15. The root's x is 0, 2, 0: keys {0, 2} rebuild frame 1 at x = 0, so
  // all 3 joints are 2 units off in frame 1 and exact elsewhere.
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(3, 9);
  v(1, 0) = 2.0;
  v.col(6).setConstant(30.0);
  const std::vector<motion::Joint> joints{
      joint("root", -1, {0, 0, 0},
            {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}),
      joint("child", 0, {0, 10, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}), joint("tip", 1, {0, 5, 0}, {})};
  const motion::Clip c = clip(joints, v, 2.54);
  const double height = motion::skeleton_height(c.skeleton);
  ASSERT_DOUBLE_EQ(height, 15.0);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    const eval::Metrics m = eval::measure(c, motion::forward_kinematics(c), {0, 2}, interp, height);
    EXPECT_EQ(m.frames, 3);
    EXPECT_EQ(m.k, 2);
    EXPECT_NEAR(m.ratio_pct, 200.0 / 3.0, 1e-12);
    EXPECT_NEAR(m.paper_error, 4.0 / 27.0, 1e-12);
    EXPECT_NEAR(m.paper_rmse, std::sqrt(4.0 / 27.0), 1e-12);
    EXPECT_NEAR(m.pos_max, 2.0, 1e-12);
    EXPECT_NEAR(m.pos_mean, 2.0 * 3 / 9.0, 1e-12);  // 3 joints × 2 units over 3 frames × 3 joints
    EXPECT_NEAR(m.pos_max_pct, 2.0 / 15.0 * 100.0, 1e-10);
    EXPECT_NEAR(m.pos_mean_pct, 2.0 / 3.0 / 15.0 * 100.0, 1e-10);
    EXPECT_NEAR(m.pos_max_cm, 5.08, 1e-12);
    EXPECT_NEAR(m.pos_mean_cm, 2.54 * 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(m.pos_p99, 2.0, 1e-12);  // 3 frames: the 99th percentile is the largest
    EXPECT_NEAR(m.pos_p99_pct, 2.0 / 15.0 * 100.0, 1e-10);
    EXPECT_NEAR(m.pos_p99_cm, 5.08, 1e-12);
    EXPECT_EQ(m.frames_within_1cm, 2);  // the keys; frame 1 is 5.08 cm off
  }
  const motion::Clip unknown = clip(joints, v, 0.0);
  const eval::Metrics m =
      eval::measure(unknown, motion::forward_kinematics(unknown), {0, 2}, Interpolation::Linear, height);
  EXPECT_TRUE(std::isnan(m.pos_max_cm));
  EXPECT_TRUE(std::isnan(m.pos_mean_cm));
  EXPECT_NEAR(m.pos_max, 2.0, 1e-12);
  EXPECT_NEAR(m.pos_p99, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(m.pos_p99_cm));
  EXPECT_FALSE(m.frames_within_1cm.has_value());
}

TEST(Metrics, NearestRank) {
  EXPECT_EQ(eval::nearest_rank(99, 1), 1);
  EXPECT_EQ(eval::nearest_rank(99, 99), 99);    // below 100 values: the largest
  EXPECT_EQ(eval::nearest_rank(99, 100), 99);   // 0.99 · 100 is not rounded up to 100
  EXPECT_EQ(eval::nearest_rank(99, 101), 100);  // ⌈99.99⌉
  EXPECT_EQ(eval::nearest_rank(99, 200), 198);
  EXPECT_EQ(eval::nearest_rank(50, 4), 2);
  EXPECT_EQ(eval::nearest_rank(100, 7), 7);
}

TEST(Metrics, P99AndFramesWithin1cmOfKnownFrameErrors) {
  // A root that only translates, in cm, keyed at its two ends where x = 0: linear interpolation
  // rebuilds x = 0 everywhere, so frame t's worst (every) joint is off by exactly |x_t|. The 198
  // inner frames hold x = v/100 + 0.005 cm for v = 1..198, shuffled (37 is prime to 198).
  const int frames = 200;
  motion::ChannelMatrix v = motion::ChannelMatrix::Zero(frames, 3);
  for (int t = 1; t <= 198; ++t) v(t, 0) = ((t * 37) % 198 + 1) / 100.0 + 0.005;
  const motion::Clip c = clip(
      {joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}), joint("tip", 0, {0, 10, 0}, {})}, v,
      1.0);
  const eval::Metrics m = eval::measure(c, motion::forward_kinematics(c), {0, frames - 1}, Interpolation::Linear, 10.0);
  // Sorted errors: 0, 0 (the keys), 0.015, 0.025, ..., 1.985. Nearest rank 198 of 200 is index
  // 197: v = 196, 1.965 cm. Within 1 cm: the 2 keys and v = 1..99 (0.995 cm); v = 100 is 1.005.
  EXPECT_NEAR(m.pos_max, 1.985, 1e-12);
  EXPECT_NEAR(m.pos_p99, 1.965, 1e-12);
  EXPECT_NEAR(m.pos_p99_cm, 1.965, 1e-12);
  EXPECT_NEAR(m.pos_p99_pct, 19.65, 1e-10);  // of a 10 cm height
  EXPECT_EQ(m.frames_within_1cm, 101);
  // The same clip in inches: the same frames, 2.54 × the centimetres, so only x ≤ 1/2.54 count.
  const motion::Clip inches = clip(c.skeleton.joints, v, 2.54);
  const eval::Metrics in =
      eval::measure(inches, motion::forward_kinematics(inches), {0, frames - 1}, Interpolation::Linear, 10.0);
  EXPECT_NEAR(in.pos_p99, 1.965, 1e-12);
  EXPECT_NEAR(in.pos_p99_cm, 1.965 * 2.54, 1e-12);
  EXPECT_EQ(in.frames_within_1cm, 2 + 38);  // v/100 + 0.005 ≤ 0.3937: v ≤ 38
}

TEST(Metrics, PositionErrorMatchesFullForwardKinematicsOfTheReconstruction) {
  // measure() skips FK on key frames; recompute every frame here and compare.
  const motion::Clip c = cmu_like_clip(120, 3);
  const motion::ClipPositions original = motion::forward_kinematics(c);
  const std::vector<int> keys{0, 9, 30, 31, 77, 119};
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    motion::Clip rebuilt = c;
    rebuilt.values = eval::reconstruct(c, keys, interp);
    const motion::ClipPositions p = motion::forward_kinematics(rebuilt);
    double sum = 0.0, max = 0.0;
    for (int t = 0; t < 120; ++t)
      for (int j = 0; j < static_cast<int>(c.skeleton.joints.size()); ++j) {
        const double d = (p.row(t).segment<3>(3 * j) - original.row(t).segment<3>(3 * j)).norm();
        sum += d;
        max = std::max(max, d);
      }
    const eval::Metrics m = eval::measure(c, original, keys, interp, 30.8);
    EXPECT_GT(max, 0.1);
    EXPECT_NEAR(m.pos_max, max, 1e-9);
    EXPECT_NEAR(m.pos_mean, sum / (120.0 * 38.0), 1e-9);
    EXPECT_NEAR(m.pos_max_pct, max / 30.8 * 100.0, 1e-9);
    EXPECT_NEAR(m.pos_max_cm, max * 2.54 / 0.45, 1e-9);
  }
}

TEST(Metrics, RatioIsKeysOverFrames) {
  const motion::Clip c = cmu_like_clip(10, 4);
  const eval::Metrics m = eval::measure(c, motion::forward_kinematics(c), {0, 4, 9}, Interpolation::Linear, 30.8);
  EXPECT_DOUBLE_EQ(m.ratio_pct, 30.0);
  EXPECT_EQ(m.k, 3);
  EXPECT_EQ(m.frames, 10);
}

TEST(Metrics, BadKeysThrow) {
  const motion::Clip c = cmu_like_clip(10, 5);
  const motion::ClipPositions pos = motion::forward_kinematics(c);
  const std::vector<std::vector<int>> bad{{}, {1, 9}, {0, 8}, {0, 10}, {0, 5, 5, 9}, {0, 6, 4, 9}, {-1, 0, 9}};
  for (const auto& keys : bad) {
    EXPECT_THROW(eval::reconstruct(c, keys, Interpolation::Linear), std::invalid_argument);
    EXPECT_THROW(eval::reconstruct(c, keys, Interpolation::Slerp), std::invalid_argument);
    EXPECT_THROW(eval::measure(c, pos, keys, Interpolation::Linear, 30.8), std::invalid_argument);
  }
  EXPECT_THROW(eval::measure(c, pos.topRows(9), {0, 9}, Interpolation::Linear, 30.8), std::invalid_argument);
  motion::Clip narrow = c;
  narrow.values.conservativeResize(10, 95);  // one value fewer than the skeleton declares
  EXPECT_THROW(eval::reconstruct(narrow, {0, 9}, Interpolation::Linear), std::invalid_argument);
  EXPECT_THROW(eval::paper_error(narrow, narrow.values), std::invalid_argument);
  try {
    eval::reconstruct(c, {0, 6, 4, 9}, Interpolation::Linear);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keys[2] = 4"), std::string::npos) << e.what();
  }
}

TEST(Interpolation, NamesRoundTrip) {
  Interpolation i = Interpolation::Linear;
  ASSERT_TRUE(eval::parse_interpolation("slerp", i));
  EXPECT_EQ(i, Interpolation::Slerp);
  EXPECT_EQ(eval::to_string(i), "slerp");
  ASSERT_TRUE(eval::parse_interpolation("linear", i));
  EXPECT_EQ(eval::to_string(i), "linear");
  ASSERT_TRUE(eval::parse_interpolation("cubic", i));
  EXPECT_EQ(i, Interpolation::Cubic);
  EXPECT_EQ(eval::to_string(i), "cubic");
  EXPECT_FALSE(eval::parse_interpolation("bezier", i));
}

// ---- Real fixtures (tests/data, provenance in tests/data/README.md) ----

namespace {
motion::Clip real_clip(const char* relative) {
  int first = 0;
  return analysis::analysed_frames(io::read_bvh(std::string(MOCAPKF_TEST_DATA) + "/" + relative), false, first);
}
}  // namespace

TEST(RealClips, UnwrappingOnlyAddsWholeTurnsAndRemovesJumps) {
  const motion::Clip c = real_clip("cmu_mb/05_06.bvh");
  ASSERT_EQ(c.frames(), 885);
  ASSERT_EQ(c.channels(), 96);
  const motion::ChannelMatrix u = eval::unwrap_rotation_channels(c);
  int jumps = 0;  // steps of more than 180° in the file: ±180° crossings (the dance spins)
  for (int t = 1; t < c.frames(); ++t)
    for (int ch = 3; ch < 96; ++ch) {
      const double turns = (u(t, ch) - c.values(t, ch)) / 360.0;
      EXPECT_NEAR(turns, std::round(turns), 1e-9);
      EXPECT_LE(std::abs(u(t, ch) - u(t - 1, ch)), 180.0);
      if (std::abs(c.values(t, ch) - c.values(t - 1, ch)) > 180.0) ++jumps;
    }
  EXPECT_GT(jumps, 0) << "the fixture is expected to cross ±180° somewhere";
}

TEST(RealClips, KnownPerturbationAndExactReconstruction) {
  const motion::Clip c = real_clip("cmu_mb/05_06.bvh");
  motion::ChannelMatrix p = c.values;
  p(400, 50) += 3.0;
  EXPECT_NEAR(eval::paper_error(c, p), 9.0 / (885.0 * 96.0), 1e-12);
  const motion::ClipPositions original = motion::forward_kinematics(c);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    const eval::Metrics m = eval::measure(c, original, all_frames(885), interp, motion::skeleton_height(c.skeleton));
    // Unwrapped key rows are the stored values plus whole turns, exact up to the last bit of a
    // ±540° double (≈ 1e-13°), hence a mean square of at most ~1e-26, not exactly 0.
    EXPECT_LT(m.paper_error, 1e-24);
    // FK of an angle plus whole turns agrees with FK of the angle to rounding (sin/cos of 540°
    // vs 180°): positions match to ~1e-14 units, far below anything a user could see.
    EXPECT_LT(m.pos_max, 1e-10);
  }
}

TEST(RealClips, MeasureAgreesWithFullForwardKinematics) {
  const motion::Clip c = real_clip("cmu_mb/05_06.bvh");
  const motion::ClipPositions original = motion::forward_kinematics(c);
  std::vector<int> keys;
  for (int t = 0; t < 885; t += 29) keys.push_back(t);
  keys.push_back(884);
  const double height = motion::skeleton_height(c.skeleton);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    motion::Clip rebuilt = c;
    rebuilt.values = eval::reconstruct(c, keys, interp);
    const motion::ClipPositions p = motion::forward_kinematics(rebuilt);
    double sum = 0.0, max = 0.0;
    const auto joints = static_cast<int>(c.skeleton.joints.size());
    for (int t = 0; t < 885; ++t)
      for (int j = 0; j < joints; ++j) {
        const double d = (p.row(t).segment<3>(3 * j) - original.row(t).segment<3>(3 * j)).norm();
        sum += d;
        max = std::max(max, d);
      }
    const eval::Metrics m = eval::measure(c, original, keys, interp, height);
    EXPECT_NEAR(m.pos_max, max, 1e-9);
    EXPECT_NEAR(m.pos_mean, sum / (885.0 * joints), 1e-9);
    EXPECT_NEAR(m.ratio_pct, 100.0 * static_cast<double>(keys.size()) / 885.0, 1e-12);
    EXPECT_GT(m.paper_error, 0.0);
  }
}

TEST(RealClips, AsfAmcReconstructsExactlyFromEveryFrameAndMeasuresInCentimetres) {
  const motion::Clip c = io::load_clip(std::string(MOCAPKF_TEST_DATA) + "/cmu_asfamc/09_06-run.amc");
  ASSERT_EQ(c.frames(), 141);
  const motion::ClipPositions original = motion::forward_kinematics(c);
  const double height = motion::skeleton_height(c.skeleton);
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Slerp}) {
    const eval::Metrics all = eval::measure(c, original, all_frames(141), interp, height);
    EXPECT_LT(all.paper_error, 1e-24);
    EXPECT_EQ(all.pos_max_cm, 0.0);
    const eval::Metrics some = eval::measure(c, original, {0, 35, 70, 105, 140}, interp, height);
    EXPECT_NEAR(some.pos_max_cm, some.pos_max * 2.54 / 0.45, 1e-9);
    EXPECT_NEAR(some.pos_max_pct, some.pos_max / height * 100.0, 1e-9);
    EXPECT_GT(some.pos_max_cm, 1.0);  // a run rebuilt from 5 frames is visibly off
  }
}

TEST(RawInterpolation, ALiteralFlipSweepsTheLongWayAndIsNotWrapped) {
  // One yaw channel stepping 2° a frame through ±180°: 175 177 179 −179 −177.
  motion::ChannelMatrix v(5, 1);
  v << 175.0, 177.0, 179.0, -179.0, -177.0;
  const motion::Clip c = clip({joint("root", -1, {0, 0, 0}, {CK::Zrotation}), joint("tip", 0, {1, 0, 0}, {})}, v, 1.0);
  const motion::ClipPositions original = motion::forward_kinematics(c);
  // Unwrapped linear: 175 → 183 is a straight line, rebuilt exactly.
  const eval::Metrics linear = eval::measure(c, original, {0, 4}, Interpolation::Linear, 1.0);
  EXPECT_LT(linear.paper_error, 1e-24);
  EXPECT_LT(linear.pos_max, 1e-12);
  // Raw: 175 → −177 straight through 0: frames 1–3 at 87, −1, −89 (errors 90, 180, −90 with no
  // wrapping), so eq. 2 = (90² + 180² + 90²) / 5.
  const motion::ChannelMatrix rebuilt = eval::reconstruct(c, {0, 4}, Interpolation::Raw);
  EXPECT_DOUBLE_EQ(rebuilt(1, 0), 87.0);
  EXPECT_DOUBLE_EQ(rebuilt(2, 0), -1.0);
  EXPECT_DOUBLE_EQ(rebuilt(3, 0), -89.0);
  EXPECT_DOUBLE_EQ(rebuilt(4, 0), -177.0);
  const eval::Metrics raw = eval::measure(c, original, {0, 4}, Interpolation::Raw, 1.0);
  EXPECT_DOUBLE_EQ(raw.paper_error, (8100.0 + 32400.0 + 8100.0) / 5.0);
  // The tip (1 unit out) at 87° instead of 177°: √2 away; at −1° instead of 179°: 2 away.
  EXPECT_NEAR(raw.pos_max, 2.0, 1e-12);
  Interpolation parsed = Interpolation::Linear;
  ASSERT_TRUE(eval::parse_interpolation("raw", parsed));
  EXPECT_EQ(parsed, Interpolation::Raw);
  EXPECT_EQ(eval::to_string(Interpolation::Raw), "raw");
}
