// ASF/AMC reading: hand-made skeletons with positions worked out on paper, the real CMU files,
// every error class, and the cross-check against the cgspeed BVH conversion of the same trial.
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/asf_amc.hpp"
#include "io/bvh.hpp"
#include "io/parse_error.hpp"
#include "motion/fk.hpp"
#include "support/test_support.hpp"

namespace {

using namespace mocapkf;
using io::ParseError;
using Kind = ParseError::Kind;
using motion::ChannelKind;

const std::filesystem::path kData = MOCAPKF_TEST_DATA;
const std::filesystem::path kBad = std::filesystem::path(MOCAPKF_ERROR_CORPUS) / "asfamc";

// Two bones: "up" (along +Y, length 2, axis rotated 90° about Z, dof rx) and its child "side"
// (along +X, length 3, no axis rotation, dofs listed rz ry). Documentation text full of
// keywords, a comment inside it, and limits over two lines with ±inf.
constexpr const char* kTinyAsf = R"(# tiny
:version 1.10
:name tiny
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
  Free text: begin end dof rx 1 2 3 # all skipped
  second line
:root
  order TX TY TZ RX RY RZ
  axis XYZ
  position 0 0 0
  orientation 0 0 0
:bonedata
  begin
    id 1
    name up
    direction 0 1 0
    length 2
    axis 0 0 90 XYZ
    dof rx
    limits (-180.0 180.0)
  end
  begin
    id 2
    name side
    direction 1 0 0
    length 3
    axis 0 0 0 XYZ
    dof rz ry
    limits (-180 180)
           (-inf inf)
  end
:hierarchy
  begin
    root up
    up side
  end
)";

// Four frames; their joint positions are worked out by hand in TinyAmcForwardKinematics.
constexpr const char* kTinyAmc = R"(#!OML:ASF tiny.asf
# comment
:FULLY-SPECIFIED
:DEGREES
1
root 1 2 3 0 0 0
up 90
side 0 0
2
side 90 90
root 0 0 0 0 0 0
up 0
3
root 0 0 0 0 0 90
up 0
side 0 0
4
up 0
side 0 0
root 0 0 0 90 0 90
)";

std::string with_crlf(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

void expect_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, const std::string& what) {
  EXPECT_LT((actual - expected).norm(), 1e-12)
      << what << ": " << actual.transpose() << " expected " << expected.transpose();
}

template <typename F>
ParseError error_of(F&& f) {
  return mocapkf::testing::error_of<ParseError>(std::forward<F>(f));
}

Eigen::Vector3d position(const motion::ClipPositions& p, int frame, int joint) {
  return {p(frame, 3 * joint), p(frame, 3 * joint + 1), p(frame, 3 * joint + 2)};
}

TEST(AsfTest, TinySkeletonStructure) {
  const motion::Skeleton s = io::parse_asf(kTinyAsf, "tiny.asf");
  ASSERT_EQ(s.joints.size(), 4u);
  EXPECT_EQ(s.joints[0].name, "root");
  EXPECT_EQ(s.joints[1].name, "up");
  EXPECT_EQ(s.joints[2].name, "side");
  EXPECT_EQ(s.joints[3].name, "side_End");
  EXPECT_TRUE(s.joints[3].end_site);
  EXPECT_EQ(s.joint_count(), 3);
  EXPECT_EQ(s.joints[1].parent, 0);
  EXPECT_EQ(s.joints[2].parent, 1);
  EXPECT_EQ(s.joints[3].parent, 2);
  // A joint sits at the start of its bone: children of the root at its origin, "side" at the
  // end of "up" (direction·length = (0,2,0)), the end site at the end of "side".
  expect_near(s.joints[1].offset, {0, 0, 0}, "up offset");
  expect_near(s.joints[2].offset, {0, 2, 0}, "side offset");
  expect_near(s.joints[3].offset, {3, 0, 0}, "end offset");

  using C = ChannelKind;
  EXPECT_EQ(s.joints[0].channels,
            (std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Xrotation, C::Yrotation, C::Zrotation}));
  EXPECT_EQ(s.joints[1].channels, (std::vector<C>{C::Xrotation}));
  EXPECT_EQ(s.joints[2].channels, (std::vector<C>{C::Zrotation, C::Yrotation}));
  // Dofs apply in listed order about fixed axes: RX RY RZ composes Rz·Ry·Rx; rz ry composes Ry·Rz.
  EXPECT_EQ(s.joints[0].rotation_order, (std::vector<std::uint8_t>{5, 4, 3}));
  EXPECT_EQ(s.joints[2].rotation_order, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(s.channel_count(), 9);
  EXPECT_EQ(s.joints[2].first_channel, 7);

  // axis 0 0 90 → C = Rz(90°).
  EXPECT_TRUE(s.joints[1].axis.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(motion::kPi / 2, Eigen::Vector3d::UnitZ())), 1e-12));
  EXPECT_TRUE(s.joints[2].axis.isApprox(Eigen::Quaterniond::Identity()));

  EXPECT_EQ(s.unit, motion::LengthUnit::AsfInchOver045);
  EXPECT_DOUBLE_EQ(s.unit_to_cm, 2.54 / 0.45);
  // Rest pose: root and "up" at 0, "side" at y = 2, its end at (3, 2, 0): 2 units tall.
  EXPECT_DOUBLE_EQ(motion::skeleton_height(s), 2.0);
}

TEST(AsfTest, CrlfGivesTheSameSkeleton) {
  const motion::Skeleton lf = io::parse_asf(kTinyAsf, "tiny.asf");
  const motion::Skeleton crlf = io::parse_asf(with_crlf(kTinyAsf), "tiny.asf");
  ASSERT_EQ(lf.joints.size(), crlf.joints.size());
  for (std::size_t j = 0; j < lf.joints.size(); ++j) {
    EXPECT_EQ(lf.joints[j].name, crlf.joints[j].name);
    EXPECT_EQ(lf.joints[j].offset, crlf.joints[j].offset);
    EXPECT_EQ(lf.joints[j].channels, crlf.joints[j].channels);
  }
}

TEST(AmcTest, TinyAmcForwardKinematics) {
  const motion::Skeleton s = io::parse_asf(kTinyAsf, "tiny.asf");
  const motion::Clip clip = io::parse_amc(with_crlf(kTinyAmc), "tiny.amc", s);
  ASSERT_EQ(clip.frames(), 4);
  ASSERT_EQ(clip.channels(), 9);
  EXPECT_EQ(clip.format, motion::Format::AsfAmc);
  EXPECT_EQ(clip.source, "tiny.amc");
  EXPECT_DOUBLE_EQ(clip.frame_time, 1.0 / 120.0);
  EXPECT_TRUE(clip.warnings.empty());
  // Frame 2 lists "side" first: values still land in the skeleton's columns.
  EXPECT_EQ(clip.values(1, 7), 90.0);
  EXPECT_EQ(clip.values(1, 8), 90.0);
  EXPECT_EQ(clip.values(1, 6), 0.0);

  const motion::ClipPositions p = motion::forward_kinematics(clip);
  // Frame 1: root at (1,2,3). "up" rx = 90° about its axis C·x = Rz(90°)·x = y, i.e. Ry(90°).
  // "side" starts at (1,2,3)+(0,2,0); its tip is (1,4,3) + Ry(90°)·(3,0,0) = (1,4,3)+(0,0,-3).
  expect_near(position(p, 0, 1), {1, 2, 3}, "f1 up");
  expect_near(position(p, 0, 2), {1, 4, 3}, "f1 side");
  expect_near(position(p, 0, 3), {1, 4, 0}, "f1 tip");
  // Frame 2: side rz = 90 then ry = 90 about fixed axes: Ry·Rz·(3,0,0) = Ry·(0,3,0) = (0,3,0).
  // (Rz·Ry would give (0,0,-3) rotated to (0,0,-3): tip (0,2,-3).)
  expect_near(position(p, 1, 2), {0, 2, 0}, "f2 side");
  expect_near(position(p, 1, 3), {0, 5, 0}, "f2 tip");
  // Frame 3: root rz = 90: everything turns about Z: side at Rz·(0,2,0) = (-2,0,0), tip + (0,3,0).
  expect_near(position(p, 2, 2), {-2, 0, 0}, "f3 side");
  expect_near(position(p, 2, 3), {-2, 3, 0}, "f3 tip");
  // Frame 4: root rx = 90, rz = 90 → Rz·Rx. Rz·Rx·(0,2,0) = Rz·(0,0,2) = (0,0,2);
  // Rz·Rx·(3,0,0) = (0,3,0). (Rx·Rz would put "side" at (-2,0,0).)
  expect_near(position(p, 3, 2), {0, 0, 2}, "f4 side");
  expect_near(position(p, 3, 3), {0, 3, 2}, "f4 tip");
}

TEST(AmcTest, RadiansAreConvertedToDegrees) {
  std::string asf = kTinyAsf;
  asf.replace(asf.find("angle deg"), 9, "angle rad");
  asf.replace(asf.find("axis 0 0 90 XYZ"), 15, "axis 0 0 1.5707963267948966 XYZ");
  const motion::Skeleton s = io::parse_asf(asf, "rad.asf");
  EXPECT_TRUE(s.joints[1].axis.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(motion::kPi / 2, Eigen::Vector3d::UnitZ())), 1e-12));
  const motion::Clip clip =
      io::parse_amc(":RADIANS\n1\nroot 1 2 3 0 0 3.141592653589793\nup 1.5707963267948966\nside 0 0\n", "rad.amc", s);
  EXPECT_NEAR(clip.values(0, 6), 90.0, 1e-12);
  EXPECT_NEAR(clip.values(0, 5), 180.0, 1e-12);
  EXPECT_EQ(clip.values(0, 0), 1.0);  // translations are not angles
  EXPECT_EQ(clip.values(0, 2), 3.0);
  const motion::ClipPositions p = motion::forward_kinematics(clip);
  // Root Rz(180°), "up" Ry(90°) as in frame 1 of the degree test: tip = (1,2,3) + Rz(180)·((0,2,0) + Ry(90)·(3,0,0)).
  expect_near(position(p, 0, 3), {1, 0, 0}, "rad tip");
}

TEST(AmcTest, MissingAngleUnitIsDegreesWithAWarning) {
  const motion::Skeleton s = io::parse_asf(kTinyAsf, "tiny.asf");
  const motion::Clip clip = io::parse_amc("1\nroot 0 0 0 0 0 0\nup 45\nside 0 0\n", "bare.amc", s);
  EXPECT_EQ(clip.values(0, 6), 45.0);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_NE(clip.warnings[0].find(":DEGREES"), std::string::npos);
}

TEST(AsfTest, Cmu01Skeleton) {
  const motion::Skeleton s = io::read_asf(kData / "cmu_asfamc" / "01.asf");
  // The CMU skeleton: root + 30 bones, 7 leaf bones (toes ×2, head, fingers ×2, thumbs ×2),
  // 62 channels (root 6 + the bones' dofs), the standard CMU count.
  EXPECT_EQ(s.joint_count(), 31);
  EXPECT_EQ(s.end_site_count(), 7);
  EXPECT_EQ(s.channel_count(), 62);
  EXPECT_EQ(s.joints[1].name, "lhipjoint");
  EXPECT_EQ(s.joints[2].name, "lfemur");
  EXPECT_TRUE(s.joints[1].channels.empty());
  // lfemur starts at the end of lhipjoint: direction 0.566809 -0.746272 0.349008 × 2.40479.
  expect_near(s.joints[2].offset / 2.40479, {0.566809, -0.746272, 0.349008}, "lfemur offset");
  EXPECT_TRUE(s.joints[2].axis.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(motion::deg_to_rad(20), Eigen::Vector3d::UnitZ())), 1e-12));
  EXPECT_EQ(s.unit, motion::LengthUnit::AsfInchOver045);
  const int head_end = s.find("head_End");
  ASSERT_GE(head_end, 0);
  EXPECT_TRUE(s.joints[static_cast<std::size_t>(head_end)].end_site);
  EXPECT_EQ(s.joints[static_cast<std::size_t>(head_end)].parent, s.find("head"));
}

TEST(AmcTest, Cmu01_01Motion) {
  const motion::Skeleton s = io::read_asf(kData / "cmu_asfamc" / "01.asf");
  const motion::Clip clip = io::read_amc(kData / "cmu_asfamc" / "01_01.amc", s);
  EXPECT_EQ(clip.frames(), 2751);  // 2751 frame-number lines in the file
  EXPECT_EQ(clip.channels(), 62);
  EXPECT_EQ(clip.source, (kData / "cmu_asfamc" / "01_01.amc").string());
  // First line of frame 1: "root 9.37216 17.8693 -17.3198 -2.01677 -7.59696 -3.23164".
  EXPECT_EQ(clip.values(0, 0), 9.37216);
  EXPECT_EQ(clip.values(0, 5), -3.23164);
  // Last frame (2751): "ltoes -4.49574" and "root 8.87868 17.8124 38.5426 178.136 -158.245 -186.922".
  EXPECT_EQ(clip.values(2750, s.joints[static_cast<std::size_t>(s.find("ltoes"))].first_channel), -4.49574);
  EXPECT_EQ(clip.values(2750, 3), 178.136);
  EXPECT_EQ(clip.values(2750, 5), -186.922);
}

TEST(AmcTest, Cmu09RunHas141Frames) {
  const motion::Skeleton s = io::read_asf(kData / "cmu_asfamc" / "09-run.asf");
  const motion::Clip clip = io::read_amc(kData / "cmu_asfamc" / "09_06-run.amc", s);
  EXPECT_EQ(clip.frames(), 141);
  EXPECT_EQ(clip.values(0, 0), 0.0917792);
}

// Every error class on a small file in tests/error_corpus/asfamc (see its README.md).
struct BadCase {
  const char* file;
  Kind kind;
  int line;          // expected line, 0 = not checked
  const char* text;  // must occur in the message
};

TEST(AsfAmcErrors, BadSkeletons) {
  const std::vector<BadCase> cases = {
      {"empty.asf", Kind::Empty, 0, "empty"},
      {"unknown_keyword.asf", Kind::Syntax, 4, ":unitz"},
      {"unknown_dof.asf", Kind::UnknownChannel, 29, "rw"},
      {"length_dof.asf", Kind::UnknownChannel, 29, "'l'"},
      {"duplicate_bone.asf", Kind::DuplicateJoint, 25, "up"},
      {"two_roots.asf", Kind::MultipleRoots, 38, "line 8"},
      {"bad_length.asf", Kind::BadNumber, 27, "3..5"},
      {"hierarchy_unknown_bone.asf", Kind::Syntax, 36, "sid"},
      {"unattached_bone.asf", Kind::Syntax, 23, "side"},
      {"short_limits.asf", Kind::Syntax, 32, "2 limit values"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.file);
    const ParseError e = error_of([&] { io::read_asf(kBad / c.file); });
    EXPECT_EQ(e.kind(), c.kind) << e.what();
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.file), std::string::npos) << e.what();
  }
}

TEST(AsfAmcErrors, BadMotions) {
  const motion::Skeleton tiny = io::read_asf(kBad / "tiny.asf");
  const std::vector<BadCase> cases = {
      {"blank.amc", Kind::Empty, 0, "empty"},
      {"binary.amc", Kind::Binary, 5, "0x00"},
      {"missing_bone.amc", Kind::MissingBone, 7, "frame 2 has no line for bone 'up'"},
      {"unknown_bone.amc", Kind::MissingBone, 7, "elbow"},
      {"frame_length.amc", Kind::FrameLength, 6, "3 values, expected 2"},
      {"nan.amc", Kind::BadNumber, 5, "nan"},
      {"not_a_number.amc", Kind::BadNumber, 6, "2x"},
      {"frame_gap.amc", Kind::Syntax, 7, "frame number 3 does not follow frame 1"},
      {"no_frames.amc", Kind::MissingMotion, 0, "no frames"},
      {"data_before_frame.amc", Kind::Syntax, 3, "before the first frame"},
      {"bone_twice.amc", Kind::Syntax, 6, "twice"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.file);
    const ParseError e = error_of([&] { io::read_amc(kBad / c.file, tiny); });
    EXPECT_EQ(e.kind(), c.kind) << e.what();
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(c.text), std::string::npos) << e.what();
  }
  // nan.amc: "up nan" — the column of the bad token is reported.
  EXPECT_EQ(error_of([&] { io::read_amc(kBad / "nan.amc", tiny); }).column(), 4);
}

TEST(AsfAmcErrors, UnreadableFile) {
  EXPECT_EQ(error_of([] { io::read_asf(kBad / "does_not_exist.asf"); }).kind(), Kind::Unreadable);
  EXPECT_EQ(error_of([] { io::read_asf(kBad); }).kind(), Kind::Unreadable);  // a directory
}

// ---- Cross-check against the cgspeed MotionBuilder BVH of the same CMU trial ----------------
//
// cmu_mb/01_01.bvh is the cgspeed conversion of cmu_asfamc/01_01.amc: it keeps ASF units (its
// offsets are the ASF direction·length, scale 1) and the root position, and inserts a T-pose as
// frame 0, so BVH frame t+1 is AMC frame t. Its skeleton differs in two places: it drops the
// thorax bone's length (Neck and the shoulders sit at the thorax start, not its end) and the
// wrist bone's length (the finger and thumb joints sit at the wrist start). So joints below the
// thorax are compared in world coordinates, the neck/head/arms relative to the neck joint
// (lowerneck ↔ Neck), and the fingers relative to the hand joint (lhand ↔ LeftFingerBase).
struct Pair {
  const char* bvh;
  const char* amc;
};
struct Group {
  Pair anchor;  // {"", ""}: world coordinates
  std::vector<Pair> joints;
};

TEST(AsfAmcCrossCheck, AgreesWithCgspeedBvhOfTheSameTrial) {
  const motion::Skeleton s = io::read_asf(kData / "cmu_asfamc" / "01.asf");
  const motion::Clip amc = io::read_amc(kData / "cmu_asfamc" / "01_01.amc", s);
  const motion::Clip bvh = io::read_bvh(kData / "cmu_mb" / "01_01.bvh");
  ASSERT_EQ(bvh.frames(), amc.frames() + 1);

  const std::vector<Group> groups = {
      {{"", ""},
       {{"Hips", "root"},
        {"LeftUpLeg", "lfemur"},
        {"LeftLeg", "ltibia"},
        {"LeftFoot", "lfoot"},
        {"LeftToeBase", "ltoes"},
        {"LeftToeBase_End", "ltoes_End"},
        {"RightUpLeg", "rfemur"},
        {"RightLeg", "rtibia"},
        {"RightFoot", "rfoot"},
        {"RightToeBase", "rtoes"},
        {"RightToeBase_End", "rtoes_End"},
        {"Spine", "upperback"},
        {"Spine1", "thorax"}}},
      {{"Neck", "lowerneck"},
       {{"Neck1", "upperneck"},
        {"Head", "head"},
        {"Head_End", "head_End"},
        {"LeftArm", "lhumerus"},
        {"LeftForeArm", "lradius"},
        {"LeftHand", "lwrist"},
        {"RightArm", "rhumerus"},
        {"RightForeArm", "rradius"},
        {"RightHand", "rwrist"}}},
      {{"LeftFingerBase", "lhand"},
       {{"LFingers", "lfingers"}, {"LFingers_End", "lfingers_End"}, {"LThumb_End", "lthumb_End"}}},
      {{"RightFingerBase", "rhand"},
       {{"RFingers", "rfingers"}, {"RFingers_End", "rfingers_End"}, {"RThumb_End", "rthumb_End"}}},
  };
  const auto index = [](const motion::Skeleton& sk, const char* name) {
    const int j = sk.find(name);
    if (j < 0) throw std::runtime_error(std::string("no joint ") + name);
    return j;
  };

  const motion::ClipPositions pa = motion::forward_kinematics(amc);
  const motion::ClipPositions pb = motion::forward_kinematics(bvh);
  double worst = 0.0;
  std::string worst_at;
  int compared = 0;
  for (int t = 0; t < amc.frames(); ++t) {
    for (const Group& g : groups) {
      const bool anchored = g.anchor.bvh[0] != '\0';
      const Eigen::Vector3d ob =
          anchored ? position(pb, t + 1, index(bvh.skeleton, g.anchor.bvh)) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d oa = anchored ? position(pa, t, index(s, g.anchor.amc)) : Eigen::Vector3d::Zero();
      for (const Pair& pair : g.joints) {
        const double d =
            ((position(pb, t + 1, index(bvh.skeleton, pair.bvh)) - ob) - (position(pa, t, index(s, pair.amc)) - oa))
                .norm();
        ++compared;
        if (d > worst) {
          worst = d;
          worst_at = std::string(pair.amc) + " frame " + std::to_string(t);
        }
      }
    }
  }
  EXPECT_EQ(compared, 2751 * 28);
  // Measured worst residual: 9.3e-5 units (rtoes_End, frame 2300), i.e. 5 µm at 2.54/0.45 cm
  // per unit. It is the rounding of the BVH text: root position to 4 decimals, offsets and
  // angles to 5, accumulated down a leg. Getting a convention wrong costs whole units: composing
  // the dofs in listed order (Rx·Ry·Rz) gives 34 units, using C⁻¹ for the bone axis 8.3 units.
  // 1e-3 units (0.06 mm) sits an order of magnitude above the rounding and four below those.
  EXPECT_LT(worst, 1e-3) << "worst at " << worst_at;
  RecordProperty("worst_residual", std::to_string(worst) + " at " + worst_at);
}

}  // namespace
