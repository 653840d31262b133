// eval::rotation_track_values against the way it was computed before it ran track by track in
// closed form (Eigen's general quaternion product per frame, kept here as the oracle) and
// against motion::euler_to_quaternion with libm's sines.
#include "eval/rotation_tracks.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "motion/fast_trig.hpp"
#include "motion/rotation.hpp"
#include "support/eval_clips.hpp"

namespace mocapkf {
namespace {

using mocapkf::testing::clip;
using mocapkf::testing::joint;
using CK = motion::ChannelKind;

CK rotation_channel(motion::Axis axis) {
  return static_cast<CK>(static_cast<int>(CK::Xrotation) + static_cast<int>(axis));
}

// The former implementation, frame by frame: the half angles' sines from sincos_degrees, the
// three axis quaternions multiplied by Eigen, each frame on the previous frame's side.
motion::ChannelMatrix oracle_values(const std::vector<eval::RotationTrack>& tracks, const motion::ChannelMatrix& v) {
  motion::ChannelMatrix out(v.rows(), eval::track_components(tracks));
  auto axis_half = [](motion::Axis axis, double half_degrees) {
    double s = 0.0, c = 0.0;
    motion::sincos_degrees(half_degrees, s, c);
    Eigen::Quaterniond q(c, 0.0, 0.0, 0.0);
    q.vec()[static_cast<int>(axis)] = s;
    return q;
  };
  for (Eigen::Index t = 0; t < v.rows(); ++t)
    for (const eval::RotationTrack& track : tracks) {
      double* q = out.row(t).data() + track.first;
      if (track.kind == eval::RotationTrack::Kind::Axis) {
        motion::sincos_degrees(0.5 * v(t, track.columns[0]), q[1], q[0]);
      } else {
        const Eigen::Quaterniond r = axis_half(track.order.axes[0], 0.5 * v(t, track.columns[0])) *
                                     axis_half(track.order.axes[1], 0.5 * v(t, track.columns[1])) *
                                     axis_half(track.order.axes[2], 0.5 * v(t, track.columns[2]));
        for (int i = 0; i < 4; ++i) q[i] = r.coeffs()[i];
      }
      if (t == 0) continue;
      const double* previous = q - out.cols();
      double dot = 0.0;
      for (int i = 0; i < track.size(); ++i) dot += q[i] * previous[i];
      if (dot < 0.0)
        for (int i = 0; i < track.size(); ++i) q[i] = -q[i];
    }
  return out;
}

// One joint per Euler order (all 12, the channels in that order), an ASF-like bone with two
// single-axis channels and one with one, over `frames` frames of random, gimbal-locked, zero,
// negative-zero, half-turn and many-turn angles (each |angle| < 2e5 degrees, the fast sines' range).
motion::Clip every_order_clip(int frames, unsigned seed) {
  std::vector<motion::Joint> joints;
  joints.push_back(joint("root", -1, {0, 0, 0}, {CK::Xposition, CK::Yposition, CK::Zposition}));
  for (const motion::EulerOrder& order : motion::all_euler_orders())
    joints.push_back(
        joint(motion::to_string(order), 0, {0, 1, 0},
              {rotation_channel(order.axes[0]), rotation_channel(order.axes[1]), rotation_channel(order.axes[2])}));
  joints.push_back(joint("radius", 1, {0, 1, 0}, {CK::Xrotation}));
  joints.push_back(joint("foot", 2, {0, 1, 0}, {CK::Zrotation, CK::Xrotation}));
  int channels = 0;
  for (const motion::Joint& j : joints) channels += static_cast<int>(j.channels.size());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> small(-200.0, 200.0), turns(-20000.0, 20000.0), unit(0.0, 1.0);
  const std::array<double, 10> special{0.0, -0.0, 90.0, -90.0, 180.0, -180.0, 360.0, 90.0 + 1e-9, -270.0, 720.0};
  motion::ChannelMatrix v(frames, channels);
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < channels; ++c) {
      const double pick = unit(rng);
      // Slow drifts mostly (neighbouring frames close), jumps often enough to flip signs.
      v(t, c) = pick < 0.3    ? special[static_cast<std::size_t>(rng() % special.size())]
                : pick < 0.45 ? turns(rng)
                : pick < 0.7  ? small(rng)
                              : 40.0 * std::sin(0.05 * t + c) + 3.0 * c;
    }
  return clip(std::move(joints), std::move(v), 1.0);
}

TEST(RotationTrackValues, EveryOrderGivesTheFormerImplementationsBits) {
  const motion::Clip c = every_order_clip(3000, 7);
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c.skeleton, true);
  ASSERT_EQ(tracks.size(), 15u);  // 12 orders, then the three single-axis channels
  for (std::size_t i = 0; i < 12; ++i) {
    ASSERT_EQ(tracks[i].kind, eval::RotationTrack::Kind::Quaternion);
    EXPECT_EQ(tracks[i].order, motion::all_euler_orders()[i]);
  }
  const motion::ChannelMatrix got = eval::rotation_track_values(tracks, c.values);
  const motion::ChannelMatrix want = oracle_values(tracks, c.values);
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), 12 * 4 + 3 * 2);
  int differ = 0, flipped = 0;
  for (Eigen::Index t = 0; t < got.rows(); ++t)
    for (Eigen::Index k = 0; k < got.cols(); ++k) {
      // Bit for bit, the signs of zeros included.
      if (got(t, k) != want(t, k) && ++differ <= 10)
        ADD_FAILURE() << "frame " << t << " column " << k << ": " << got(t, k) << " against " << want(t, k);
      if (t > 0 && k % 4 == 3 && k < 48) {
        // Each quaternion as stored: the w component's sign against the fresh product's.
        const double* row = c.values.row(t).data();
        std::array<double, 4> fresh{};
        eval::track_rotation(tracks[static_cast<std::size_t>(k / 4)], row, fresh.data());
        flipped += fresh[3] * got(t, k) < 0.0;
      }
    }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(flipped, 1000) << "the data must make the sign continuity work";
}

TEST(RotationTrackValues, AgreeWithLibmsEulerToQuaternion) {
  // The same rotations as motion::euler_to_quaternion with libm's sines, up to the sign each
  // frame took: to 1e-15 for angles within a few turns (the reference's own radians conversion
  // of many turns costs more ulps).
  const motion::Clip c = every_order_clip(2000, 11);
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c.skeleton, true);
  const motion::ChannelMatrix got = eval::rotation_track_values(tracks, c.values);
  double worst_small = 0.0, worst = 0.0;
  for (Eigen::Index t = 0; t < got.rows(); ++t) {
    const double* row = c.values.row(t).data();
    for (const eval::RotationTrack& track : tracks) {
      std::array<double, 4> want{};
      eval::track_rotation(track, row, want.data());
      double dot = 0.0, largest = 0.0;
      for (int i = 0; i < track.size(); ++i) dot += want[static_cast<std::size_t>(i)] * got(t, track.first + i);
      const int angles = track.kind == eval::RotationTrack::Kind::Axis ? 1 : 3;
      for (int i = 0; i < angles; ++i)
        largest = std::max(largest, std::abs(row[track.columns[static_cast<std::size_t>(i)]]));
      const double sign = dot < 0.0 ? -1.0 : 1.0;
      for (int i = 0; i < track.size(); ++i) {
        const double error = std::abs(sign * got(t, track.first + i) - want[static_cast<std::size_t>(i)]);
        worst = std::max(worst, error);
        if (largest <= 720.0) worst_small = std::max(worst_small, error);
      }
    }
  }
  EXPECT_LT(worst_small, 1e-15);
  EXPECT_LT(worst, 1e-13);
}

TEST(RotationTrackValues, AnglesBeyondTheFastRangeTakeLibmsSines) {
  // 3e6 degrees is beyond sincos_degrees' tested range: that angle alone takes libm's sines; the
  // other angles of its frame keep the fast ones. A NaN angle gives a NaN rotation.
  motion::ChannelMatrix v(3, 4);
  v << 10.0, 20.0, 30.0, 5.0, 11.0, 21.0, 31.0, 3.0e6 + 40.0, 12.0, std::nan(""), 32.0, 6.0;
  const motion::Clip c = clip({joint("root", -1, {0, 0, 0}, {CK::Zrotation, CK::Yrotation, CK::Xrotation}),
                               joint("elbow", 0, {0, 1, 0}, {CK::Xrotation}), joint("tip", 1, {0, 1, 0}, {})},
                              v, 1.0);
  const std::vector<eval::RotationTrack> tracks = eval::rotation_tracks(c.skeleton, true);
  ASSERT_EQ(tracks.size(), 2u);
  const motion::ChannelMatrix got = eval::rotation_track_values(tracks, v);
  const double radians = motion::deg_to_rad(0.5 * v(1, 3));
  const double sign = got(1, 4) * std::cos(radians) < 0.0 ? -1.0 : 1.0;
  EXPECT_EQ(sign * got(1, 4), std::cos(radians));
  EXPECT_EQ(sign * got(1, 5), std::sin(radians));
  const motion::ChannelMatrix root = oracle_values({tracks[0]}, v);
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(got(t, i), root(t, i)) << t << " " << i;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(got(2, i))) << i;
}

}  // namespace
}  // namespace mocapkf
