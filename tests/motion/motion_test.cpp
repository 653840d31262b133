// Rotations, skeleton bookkeeping and forward kinematics, against answers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "motion/clip.hpp"
#include "motion/fast_trig.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"

using namespace mocapkf::motion;

namespace {

constexpr double kTol = 1e-12;

Eigen::Vector3d v(double x, double y, double z) { return {x, y, z}; }

Joint make_joint(std::string name, int parent, Eigen::Vector3d offset, std::vector<ChannelKind> channels) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.channels = std::move(channels);
  for (std::size_t c = 0; c < j.channels.size(); ++c)
    if (is_rotation(j.channels[c])) j.rotation_order.push_back(static_cast<std::uint8_t>(c));
  return j;
}

using CK = ChannelKind;

}  // namespace

TEST(Rotation, AxisRotationsTurnUnitVectorsTheRightWay) {
  const double q = deg_to_rad(90);
  EXPECT_TRUE((axis_rotation(Axis::Z, q) * v(1, 0, 0)).isApprox(v(0, 1, 0), kTol));
  EXPECT_TRUE((axis_rotation(Axis::X, q) * v(0, 1, 0)).isApprox(v(0, 0, 1), kTol));
  EXPECT_TRUE((axis_rotation(Axis::Y, q) * v(0, 0, 1)).isApprox(v(1, 0, 0), kTol));
}

TEST(Rotation, EveryOrderMatchesAxisByAxisQuaternionProduct) {
  const Eigen::Vector3d angles(0.3, -0.7, 1.1);
  for (const EulerOrder& order : all_euler_orders()) {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int i = 0; i < 3; ++i)
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angles[i], Eigen::Vector3d::Unit(static_cast<int>(order.axes[i]))));
    EXPECT_TRUE(euler_to_matrix(angles, order).isApprox(q.toRotationMatrix(), 1e-12)) << to_string(order);
    EXPECT_TRUE(euler_to_quaternion(angles, order).toRotationMatrix().isApprox(q.toRotationMatrix(), 1e-12))
        << to_string(order);
  }
}

TEST(Rotation, EulerRoundTripsAwayFromGimbalLockForEveryOrder) {
  const std::vector<Eigen::Vector3d> samples{{0.3, -0.7, 1.1}, {-2.5, 0.2, 3.0}, {1.0, 1.2, -0.4}, {0.0, 0.5, 0.0}};
  for (const EulerOrder& order : all_euler_orders()) {
    const bool proper = order.axes[0] == order.axes[2];
    for (Eigen::Vector3d a : samples) {
      if (proper) a[1] = std::abs(a[1]) + 0.1;  // proper orders put the middle angle in (0, pi)
      const Eigen::Vector3d back = quaternion_to_euler(euler_to_quaternion(a, order), order);
      EXPECT_TRUE(back.isApprox(a, 1e-9)) << to_string(order) << " " << a.transpose() << " -> " << back.transpose();
    }
  }
}

TEST(Rotation, GimbalLockStillReproducesTheMatrix) {
  for (const EulerOrder& order : all_euler_orders()) {
    const bool proper = order.axes[0] == order.axes[2];
    const Eigen::Vector3d a(0.4, proper ? 0.0 : kPi / 2, -0.9);
    const Eigen::Matrix3d m = euler_to_matrix(a, order);
    EXPECT_TRUE(euler_to_matrix(matrix_to_euler(m, order), order).isApprox(m, 1e-9)) << to_string(order);
  }
}

TEST(Rotation, ParseOrderAndQuaternionAngle) {
  EulerOrder o;
  ASSERT_TRUE(parse_euler_order("zxy", o));
  EXPECT_EQ(to_string(o), "ZXY");
  EXPECT_FALSE(parse_euler_order("ZZY", o));
  EXPECT_FALSE(parse_euler_order("XY", o));
  const auto a = axis_quaternion(Axis::Y, 0.25);
  const auto b = axis_quaternion(Axis::Y, 1.0);
  EXPECT_NEAR(quaternion_angle(a, b), 0.75, 1e-12);
  EXPECT_NEAR(quaternion_angle(a, Eigen::Quaterniond(-a.coeffs())), 0.0, 1e-7);  // q and −q: same rotation
}

TEST(Skeleton, ChannelColumnsCountsAndLookup) {
  Skeleton s;
  s.joints.push_back(
      make_joint("Hips", -1, v(0, 0, 0),
                 {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  s.joints.push_back(make_joint("Spine", 0, v(0, 1, 0), {CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  Joint end = make_joint("Spine_End", 1, v(0, 1, 0), {});
  end.end_site = true;
  s.joints.push_back(end);
  s.assign_channel_columns();
  EXPECT_EQ(s.channel_count(), 9);
  EXPECT_EQ(s.joint_count(), 2);
  EXPECT_EQ(s.end_site_count(), 1);
  EXPECT_EQ(s.joints[1].first_channel, 6);
  EXPECT_EQ(s.joints[2].first_channel, 9);
  EXPECT_EQ(s.find("Spine"), 1);
  EXPECT_EQ(s.find("spine"), -1);
  EXPECT_EQ(s.children(0), std::vector<int>{1});
  EXPECT_EQ(parse_channel_kind("Yrotation"), CK::Yrotation);
  EXPECT_FALSE(parse_channel_kind("Wrotation").has_value());
}

// A three-bone arm along +X: shoulder at the root, elbow 2 units out, wrist 1.5 further, tip 0.5.
class ArmChain : public ::testing::Test {
 protected:
  void SetUp() override {
    s.joints.push_back(
        make_joint("Root", -1, v(0, 0, 0),
                   {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Yrotation, CK::Xrotation}));
    s.joints.push_back(make_joint("Elbow", 0, v(2, 0, 0), {CK::Zrotation, CK::Yrotation, CK::Xrotation}));
    s.joints.push_back(make_joint("Wrist", 1, v(1.5, 0, 0), {CK::Zrotation, CK::Yrotation, CK::Xrotation}));
    Joint tip = make_joint("Wrist_End", 2, v(0.5, 0, 0), {});
    tip.end_site = true;
    s.joints.push_back(tip);
    s.assign_channel_columns();
  }
  FramePositions run(std::vector<double> values) {
    ForwardKinematics fk(s);
    FramePositions p(3, 4);
    fk.frame(values.data(), p);
    return p;
  }
  Skeleton s;
};

TEST_F(ArmChain, RestPoseIsTheSumOfOffsets) {
  const auto p = run({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(p.col(1).isApprox(v(2, 0, 0), kTol));
  EXPECT_TRUE(p.col(2).isApprox(v(3.5, 0, 0), kTol));
  EXPECT_TRUE(p.col(3).isApprox(v(4, 0, 0), kTol));
}

TEST_F(ArmChain, NinetyDegreeTurnsCompose) {
  // Root moved to (1, 2, 3); root turns 90° about Z (arm now along +Y); elbow 90° about Z again
  // (forearm along −X); wrist 90° about Y (hand: local +X → −Z turned by the two Z turns → ... ).
  const auto p = run({1, 2, 3, 90, 0, 0, 90, 0, 0, 0, 90, 0});
  EXPECT_TRUE(p.col(0).isApprox(v(1, 2, 3), kTol));
  EXPECT_TRUE(p.col(1).isApprox(v(1, 4, 3), kTol));
  EXPECT_TRUE(p.col(2).isApprox(v(-0.5, 4, 3), kTol));
  // Global rotation at the wrist: Rz(180)·Ry(90); its +X axis: Ry(90)·x = −z, Rz(180)·(−z) = −z.
  EXPECT_TRUE(p.col(3).isApprox(v(-0.5, 4, 2.5), kTol));
}

TEST_F(ArmChain, ChannelOrderDecidesComposition) {
  // Elbow channels Z Y X with Z = 90 and Y = 90: R = Rz(90)·Ry(90); applied to the wrist offset
  // (1.5, 0, 0): Ry(90)·x = −z, Rz(90)·(−z) = −z → wrist at (2, 0, −1.5).
  const auto p = run({0, 0, 0, 0, 0, 0, 90, 90, 0, 0, 0, 0});
  EXPECT_TRUE(p.col(2).isApprox(v(2, 0, -1.5), kTol));
  // The same values with the elbow's order reversed (X Y Z list, so R = Ry(90)·Rz(90)): x → y → y.
  s.joints[1].channels = {CK::Xrotation, CK::Yrotation, CK::Zrotation};
  const auto q = run({0, 0, 0, 0, 0, 0, 0, 90, 90, 0, 0, 0});
  EXPECT_TRUE(q.col(2).isApprox(v(2, 1.5, 0), kTol));
}

TEST_F(ArmChain, AxisConjugationRotatesAboutTheBoneAxis) {
  // An ASF-style bone axis C = Rz(90): a local X rotation then turns about the world Y axis.
  s.joints[1].axis = axis_quaternion(Axis::Z, deg_to_rad(90));
  s.joints[1].channels = {CK::Xrotation};
  s.joints[1].rotation_order = {0};
  s.joints[2].channels.clear();
  s.joints[2].rotation_order.clear();
  s.assign_channel_columns();
  ForwardKinematics fk(s);
  FramePositions p(3, 4);
  const std::vector<double> values{0, 0, 0, 0, 0, 0, 90};
  fk.frame(values.data(), p);
  // C·Rx(90)·C⁻¹ = Ry(−90)... worked out: C⁻¹ x = −y, Rx(90)(−y) = −z, C(−z) = −z.
  EXPECT_TRUE(p.col(2).isApprox(v(2, 0, -1.5), kTol));
}

TEST_F(ArmChain, PositionChannelsReplaceTheOffset) {
  s.joints[1].channels.insert(s.joints[1].channels.begin(), CK::Yposition);
  s.joints[1].rotation_order = {1, 2, 3};
  s.assign_channel_columns();
  // Elbow Yposition = 5 replaces offset.y (0): elbow at (2, 5, 0).
  const auto p = run({0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(p.col(1).isApprox(v(2, 5, 0), kTol));
  EXPECT_TRUE(p.col(3).isApprox(v(4, 5, 0), kTol));
}

TEST_F(ArmChain, WholeClipEqualsFrameByFrame) {
  Clip clip;
  clip.skeleton = s;
  clip.values.resize(3, 12);
  for (int t = 0; t < 3; ++t)
    for (int c = 0; c < 12; ++c) clip.values(t, c) = 10.0 * t + c;
  const ClipPositions all = forward_kinematics(clip);
  ASSERT_EQ(all.rows(), 3);
  ASSERT_EQ(all.cols(), 12);
  for (int t = 0; t < 3; ++t) {
    std::vector<double> row(clip.values.row(t).data(), clip.values.row(t).data() + 12);
    const auto p = run(row);
    for (int j = 0; j < 4; ++j) EXPECT_TRUE(all.block(t, 3 * j, 1, 3).transpose().isApprox(p.col(j), 1e-12));
  }
}

TEST_F(ArmChain, HeightIsTheVerticalExtentOfTheRestPose) {
  EXPECT_DOUBLE_EQ(skeleton_height(s), 0.0);  // a horizontal arm has no height
  s.joints[1].offset = v(0, -2, 0);
  s.joints[2].offset = v(0, -1.5, 0);
  EXPECT_DOUBLE_EQ(skeleton_height(s), 3.5);  // the tip points along +X: no extra height
}

namespace {

// A hips + 4-joint chain clip whose rotation channels follow `value(t, c)`.
Clip chain_clip(int frames, const std::function<double(int, int)>& value) {
  Clip clip;
  Skeleton& s = clip.skeleton;
  s.joints.push_back(
      make_joint("Hips", -1, v(0, 0, 0),
                 {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  for (int j = 1; j <= 4; ++j) {
    std::string name = "J";
    name += std::to_string(j);  // (not "J" + ...: GCC 12 raises a false -Wrestrict there)
    s.joints.push_back(make_joint(name, j - 1, v(0, 1, 0), {CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  }
  s.assign_channel_columns();
  clip.values = ChannelMatrix::Zero(frames, s.channel_count());
  for (int t = 0; t < frames; ++t)
    for (int c = 3; c < s.channel_count(); ++c) clip.values(t, c) = value(t, c);
  return clip;
}

}  // namespace

TEST(Clip, InsertedTposeIsDetectedOnlyWhenFrameZeroIsARestPose) {
  Clip clip = chain_clip(5, [](int t, int c) { return t == 0 ? 0.0 : 20.0 + t + c; });
  EXPECT_TRUE(has_inserted_tpose(clip));
  clip.values(0, 4) = 17.0;  // one leg at 17° in the T-pose, as cgspeed MB files have: still a T-pose
  EXPECT_TRUE(has_inserted_tpose(clip));
  clip.values.row(0) = clip.values.row(1);  // frame 0 a real pose
  EXPECT_FALSE(has_inserted_tpose(clip));
  const Clip two = select_frames(clip, {4, 0});
  EXPECT_EQ(two.frames(), 2);
  EXPECT_EQ(two.values(0, 5), clip.values(4, 5));
}

TEST(FastTrig, MatchesLibmToRoundingOverAWideRange) {
  std::vector<double> angles;
  for (int i = -1000; i <= 1000; ++i) angles.push_back(i * 0.37);        // dense near 0
  for (int i = -40; i <= 40; ++i) angles.push_back(i * 45.0);            // octant boundaries
  for (int i = 0; i < 2000; ++i) angles.push_back(-1e5 + i * 100.0123);  // large angles
  std::vector<double> s(angles.size()), c(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) sincos_degrees(angles[i], s[i], c[i]);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const long double rad = static_cast<long double>(angles[i]) * 3.14159265358979323846264338327950288L / 180.0L;
    EXPECT_NEAR(s[i], static_cast<double>(std::sin(rad)), 1e-15) << angles[i];
    EXPECT_NEAR(c[i], static_cast<double>(std::cos(rad)), 1e-15) << angles[i];
  }
  double s90, c90;
  sincos_degrees(90.0, s90, c90);
  EXPECT_EQ(s90, 1.0);
  EXPECT_EQ(c90, 0.0);
}

namespace {

// Bone axes, 1- and 2-dof joints, non-root positions, end sites, and 300 frames (more than one
// block, and a partial last block).
Clip general_clip() {
  Skeleton s;
  s.joints.push_back(
      make_joint("Root", -1, v(0.5, 1, 0),
                 {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  s.joints.push_back(make_joint("A", 0, v(0, 2, 0.5), {CK::Xrotation}));
  s.joints.back().axis = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  s.joints.push_back(make_joint("B", 1, v(1, 0, 0), {CK::Yposition, CK::Zrotation, CK::Yrotation}));
  s.joints.push_back(make_joint("C", 0, v(-1, 0, 0), {CK::Yrotation, CK::Xrotation}));
  s.joints.back().axis = axis_quaternion(Axis::Z, 1.1);
  Joint tip = make_joint("C_End", 3, v(0, -3, 0), {});
  tip.end_site = true;
  s.joints.push_back(tip);
  s.assign_channel_columns();
  Clip clip;
  clip.skeleton = s;
  clip.values.resize(300, s.channel_count());
  for (int t = 0; t < 300; ++t)
    for (int c = 0; c < s.channel_count(); ++c)
      clip.values(t, c) = 170.0 * std::sin(0.37 * t + 1.3 * c) + (c == 6 ? 400.0 : 0.0);
  return clip;
}

}  // namespace

TEST(ForwardKinematicsClip, BlocksEqualFrameByFrameOnAGeneralSkeleton) {
  const Clip clip = general_clip();
  const Skeleton& s = clip.skeleton;
  const ClipPositions all = forward_kinematics(clip);
  ForwardKinematics fk(s);
  FramePositions p(3, 5);
  for (int t = 0; t < 300; ++t) {
    fk.frame(clip.values.row(t).data(), p);
    for (int j = 0; j < 5; ++j)
      EXPECT_TRUE(all.block(t, 3 * j, 1, 3).transpose().isApprox(p.col(j), 1e-12)) << "frame " << t << " joint " << j;
  }
}

TEST(ForwardKinematicsClip, LanesGiveTheBitsOfTheWholeClipPass) {
  // The budget selector judges frames through lanes() and measure() reports clip(): a tolerance
  // accepted by one must be the error reported by the other, to the last bit.
  // 297 frames: clip()'s last block has 41, so its last quad of frames is padded.
  for (const int length : {300, 297}) {
    Clip clip = general_clip();
    clip.values.conservativeResize(length, clip.values.cols());
    const ClipPositions all = forward_kinematics(clip);
    ForwardKinematics fk(clip.skeleton);
    const int lanes = ForwardKinematics::kLanes;
    const auto channels = static_cast<std::size_t>(clip.channels());
    std::vector<double> rows(lanes * channels), out(static_cast<std::size_t>(lanes) * all.cols());
    for (int first : {0, 7, 133, length - lanes}) {
      for (int i = 0; i < lanes; ++i)
        for (std::size_t c = 0; c < channels; ++c)
          rows[i * channels + c] = clip.values(first + i, static_cast<Eigen::Index>(c));
      fk.lanes(rows.data(), out.data());
      for (int i = 0; i < lanes; ++i)
        for (Eigen::Index c = 0; c < all.cols(); ++c)
          EXPECT_EQ(out[static_cast<std::size_t>(i * all.cols() + c)], all(first + i, c))
              << length << " frames: frame " << first + i << " column " << c;
    }
  }
}

TEST(ForwardKinematicsClip, LanesOfASkeletonWithoutRotationChannels) {
  // A root that only translates and an end site: no angles at all. lanes() once sized its
  // workspace by the angle count, so here it never sized it and wrote out of bounds.
  Skeleton s;
  s.joints.push_back(make_joint("Hips", -1, v(0, 0, 0), {CK::Xposition, CK::Yposition, CK::Zposition}));
  s.joints.push_back(make_joint("Head", 0, v(0, 10, 0), {}));
  s.assign_channel_columns();
  ForwardKinematics fk(s);
  const int lanes = ForwardKinematics::kLanes;
  std::vector<double> rows(static_cast<std::size_t>(lanes) * 3), out(static_cast<std::size_t>(lanes) * 6);
  for (int i = 0; i < lanes; ++i) rows[static_cast<std::size_t>(3 * i)] = i;  // x = i
  fk.lanes(rows.data(), out.data());
  for (int i = 0; i < lanes; ++i) {
    EXPECT_EQ(out[static_cast<std::size_t>(6 * i + 0)], i);     // Hips x
    EXPECT_EQ(out[static_cast<std::size_t>(6 * i + 3)], i);     // Head x
    EXPECT_EQ(out[static_cast<std::size_t>(6 * i + 4)], 10.0);  // Head y
  }
}

TEST(ForwardKinematicsClip, AHugeSkeletonGoesFourFramesAtATimeWithTheSameResults) {
  // 4,000 chained joints: a 64-frame workspace would take 40 MB, so clip() takes the narrow path.
  Skeleton s;
  for (int j = 0; j < 4000; ++j) {
    Joint joint =
        j == 0 ? make_joint("J", -1, v(0, 0, 0),
                            {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Xrotation, CK::Yrotation})
               : make_joint("J", j - 1, v(0.1, 1, 0), {CK::Zrotation, CK::Xrotation, CK::Yrotation});
    s.joints.push_back(joint);
  }
  s.assign_channel_columns();
  Clip clip;
  clip.skeleton = s;
  clip.values.resize(7, s.channel_count());  // one group of 4 and a partial one
  for (int t = 0; t < 7; ++t)
    for (int c = 0; c < s.channel_count(); ++c) clip.values(t, c) = 0.05 * std::sin(0.3 * t + 0.7 * c);
  const ClipPositions all = forward_kinematics(clip);
  ForwardKinematics fk(s);
  FramePositions p(3, 4000);
  for (int t = 0; t < 7; ++t) {
    fk.frame(clip.values.row(t).data(), p);
    for (int j : {0, 1, 1999, 3999})
      EXPECT_TRUE(all.block(t, 3 * j, 1, 3).transpose().isApprox(p.col(j), 1e-9)) << "frame " << t << " joint " << j;
  }
}

TEST(ForwardKinematicsClip, OneJointsChainGivesItsPosition) {
  const Clip clip = general_clip();
  const ClipPositions all = forward_kinematics(clip);
  ForwardKinematics fk(clip.skeleton);
  for (int t : {0, 1, 150, 299})
    for (int j = 0; j < 5; ++j)
      EXPECT_TRUE(
          fk.joint_position(clip.values.row(t).data(), j).isApprox(all.block(t, 3 * j, 1, 3).transpose(), 1e-12))
          << "frame " << t << " joint " << j;
}

namespace {

double motion_value(int t, int c) { return 30.0 + c + 5.0 * std::sin(0.05 * t + c); }

}  // namespace

TEST(Clip, InsertedPoseJumpBlendHeldAndSlowStarts) {
  // MB: frame 0 at rest, then straight into the motion.
  const Clip jump = chain_clip(200, [](int t, int c) { return t == 0 ? 0.0 : motion_value(t, c); });
  EXPECT_EQ(detect_inserted_pose(jump).tpose_frames, 1);
  EXPECT_EQ(detect_inserted_pose(jump).blend_frames, 0);
  // DAZ-like: rest, then frames 1–4 blend in with weights 0.2 … 0.8; the motion proper from frame 5.
  const Clip blend = chain_clip(200, [](int t, int c) { return std::min(1.0, t / 5.0) * motion_value(t, c); });
  EXPECT_EQ(detect_inserted_pose(blend).tpose_frames, 1);
  EXPECT_EQ(detect_inserted_pose(blend).blend_frames, 4);
  EXPECT_EQ(detect_inserted_pose(blend).skipped(), 5);
  // A real T-pose held for 30 frames, then the motion blends in: nothing is inserted.
  const Clip held =
      chain_clip(200, [](int t, int c) { return t < 30 ? 0.0 : std::min(1.0, (t - 30) / 5.0) * motion_value(t, c); });
  EXPECT_EQ(detect_inserted_pose(held).skipped(), 0);
  EXPECT_FALSE(has_inserted_tpose(held));
  // Leaving rest at the clip's own pace (0.3° a frame, as it moves later): nothing is inserted.
  const Clip slow = chain_clip(200, [](int t, int c) { return 0.3 * t + 0.01 * c; });
  EXPECT_EQ(detect_inserted_pose(slow).skipped(), 0);
  // A blend that never settles within 0.5 s is no blend: only frame 0 goes.
  const Clip fast = chain_clip(200, [](int t, int c) { return t == 0 ? 0.0 : (t % 2 ? 40.0 : -40.0) + c; });
  EXPECT_LE(detect_inserted_pose(fast).skipped(), 1);
}

TEST(ForwardKinematicsClip, QuaternionJointsGiveTheAnglesPositionsAndLanesTheirBits) {
  // Root and a bone-axis joint given as quaternions (x, y, z, w at columns 0 and 4 of 9), a
  // 1-dof joint by its angle: the positions are those of the angles to rounding, and lanes()
  // gives each frame the bits clip() gives it, as measure() and the budget checker need.
  Skeleton s;
  s.joints.push_back(
      make_joint("Root", -1, v(0.5, 1, 0),
                 {CK::Xposition, CK::Yposition, CK::Zposition, CK::Zrotation, CK::Xrotation, CK::Yrotation}));
  s.joints.push_back(make_joint("A", 0, v(0, 2, 0.5), {CK::Xrotation, CK::Yrotation, CK::Zrotation}));
  s.joints.back().axis = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  s.joints.push_back(make_joint("B", 1, v(1, 0, 0), {CK::Zrotation}));
  Joint tip = make_joint("B_End", 2, v(0, -3, 0), {});
  tip.end_site = true;
  s.joints.push_back(tip);
  s.assign_channel_columns();
  const int frames = 297;  // a partial last block
  ChannelMatrix values(frames, s.channel_count());
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < s.channel_count(); ++c) values(t, c) = 170.0 * std::sin(0.37 * t + 1.3 * c);
  ChannelMatrix quaternions = ChannelMatrix::Zero(frames, 9);
  const std::vector<int> first{0, 4, -1, -1};
  for (int t = 0; t < frames; ++t)
    for (int j = 0; j < 2; ++j) {
      const Joint& joint = s.joints[static_cast<std::size_t>(j)];
      EulerOrder order;
      Eigen::Vector3d radians;
      for (int i = 0; i < 3; ++i) {
        const std::uint8_t index = joint.rotation_order[static_cast<std::size_t>(i)];
        order.axes[static_cast<std::size_t>(i)] = axis_of(joint.channels[index]);
        radians[i] = deg_to_rad(values(t, joint.first_channel + index));
      }
      const Eigen::Quaterniond q = euler_to_quaternion(radians, order);
      // Either sign: the rotation is the same.
      for (int k = 0; k < 4; ++k)
        quaternions(t, first[static_cast<std::size_t>(j)] + k) = (t % 2 ? -1 : 1) * q.coeffs()[k];
    }
  ClipPositions from_angles, from_quaternions;
  ForwardKinematics(s).clip(values, from_angles);
  ForwardKinematics fk(s, first, 9);
  fk.clip(values, quaternions, from_quaternions);
  ASSERT_EQ(from_quaternions.rows(), frames);
  EXPECT_LT((from_quaternions - from_angles).cwiseAbs().maxCoeff(), 1e-12);
  // The angles of the quaternion joints are not read: garbage there changes nothing.
  ChannelMatrix scrambled = values;
  for (int t = 0; t < frames; ++t)
    for (int c = 3; c < 9; ++c) scrambled(t, c) = 1e3 * t;
  ClipPositions from_scrambled;
  fk.clip(scrambled, quaternions, from_scrambled);
  EXPECT_EQ(from_scrambled, from_quaternions);
  // Without quaternion rows the same object reads every angle again: the angles' bits.
  ClipPositions angles_again;
  fk.clip(values, angles_again);
  EXPECT_EQ(angles_again, from_angles);

  const int lanes = ForwardKinematics::kLanes;
  const auto channels = static_cast<std::size_t>(s.channel_count());
  std::vector<double> rows(lanes * channels), q(lanes * 9), out(static_cast<std::size_t>(lanes) * from_angles.cols());
  for (int start : {0, 61, frames - lanes}) {
    for (int i = 0; i < lanes; ++i) {
      for (std::size_t c = 0; c < channels; ++c)
        rows[i * channels + c] = values(start + i, static_cast<Eigen::Index>(c));
      for (std::size_t c = 0; c < 9; ++c) q[i * 9 + c] = quaternions(start + i, static_cast<Eigen::Index>(c));
    }
    fk.lanes(rows.data(), q.data(), out.data());
    for (int i = 0; i < lanes; ++i)
      for (Eigen::Index c = 0; c < from_angles.cols(); ++c)
        EXPECT_EQ(out[static_cast<std::size_t>(i * from_angles.cols() + c)], from_quaternions(start + i, c))
            << "frame " << start + i << " column " << c;
    for (int j = 0; j < 4; ++j)
      EXPECT_TRUE(fk.joint_position(rows.data(), q.data(), j)
                      .isApprox(from_angles.block(start, 3 * j, 1, 3).transpose(), 1e-12))
          << "frame " << start << " joint " << j;
  }
}
