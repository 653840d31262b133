// BVH reading and writing: every real fixture against its MANIFEST counts, hand-made texts with
// known answers, whitespace variants, and write → read round trips (values and FK).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/bvh.hpp"
#include "io/bvh_names.hpp"
#include "io/parse_error.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"

namespace {

using mocapkf::motion::ChannelKind;
using mocapkf::motion::Clip;
using mocapkf::motion::Joint;
using mocapkf::motion::Skeleton;
namespace io = mocapkf::io;
namespace motion = mocapkf::motion;

const std::filesystem::path kData = MOCAPKF_TEST_DATA;

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write_to_string(const Clip& clip, const io::BvhWriteOptions& options = {}) {
  std::ostringstream out;
  io::write_bvh(clip, out, options);
  return out.str();
}

// Appends a joint with Z, X, Y rotation channels composed in that order.
void add_zxy_joint(Clip& clip, const char* name, int parent, const Eigen::Vector3d& offset) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = offset;
  j.channels = {ChannelKind::Zrotation, ChannelKind::Xrotation, ChannelKind::Yrotation};
  j.rotation_order = {0, 1, 2};
  clip.skeleton.joints.push_back(std::move(j));
}

void expect_same_skeleton(const Skeleton& a, const Skeleton& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const Joint& x = a.joints[j];
    const Joint& y = b.joints[j];
    EXPECT_EQ(x.name, y.name) << j;
    EXPECT_EQ(x.parent, y.parent) << x.name;
    EXPECT_EQ(x.offset, y.offset) << x.name;
    EXPECT_EQ(x.channels, y.channels) << x.name;
    EXPECT_EQ(x.first_channel, y.first_channel) << x.name;
    EXPECT_EQ(x.rotation_order, y.rotation_order) << x.name;
    EXPECT_EQ(x.end_site, y.end_site) << x.name;
  }
}

void expect_same_clip(const Clip& a, const Clip& b) {
  expect_same_skeleton(a.skeleton, b.skeleton);
  EXPECT_EQ(a.frame_time, b.frame_time);
  ASSERT_EQ(a.values.rows(), b.values.rows());
  ASSERT_EQ(a.values.cols(), b.values.cols());
  EXPECT_TRUE(a.values == b.values);
}

// Values equal to 1e-6 relative (absolute near zero).
void expect_values_near(const motion::ChannelMatrix& a, const motion::ChannelMatrix& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  int reported = 0;
  for (Eigen::Index t = 0; t < a.rows(); ++t)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      if (std::abs(a(t, c) - b(t, c)) > 1e-6 * std::max(1.0, std::abs(a(t, c))) && reported++ < 5)
        ADD_FAILURE() << "frame " << t << " channel " << c << ": " << a(t, c) << " vs " << b(t, c);
}

// ---------------------------------------------------------------------------------------------
// Real fixtures. Counts are the collection's MANIFEST (tests/data/README.md); first and last values
// read off the files' text.

struct Fixture {
  const char* path;
  const char* root;
  int joints;  // not end sites
  int end_sites;
  int channels;
  int frames;
  double frame_time;
  double first[3];  // first three values of frame 0
  double last;      // last value of the last frame
};

const Fixture kFixtures[] = {
    {"cmu_mb/01_01.bvh", "Hips", 31, 7, 96, 2752, 0.0083333, {9.3722, 17.8693, -17.3198}, -0.9244},
    {"cmu_mb/05_06.bvh", "Hips", 31, 7, 96, 885, 0.008333, {1.748834, 17.406838, -35.236905}, 14.1061},
    {"cmu_mb/rest_tpose.bvh", "Hips", 31, 7, 96, 1, 0.041667, {0, 0, 0}, 0},
    {"cmu_daz/09_06.bvh", "hip", 43, 14, 132, 142, 0.00833333, {0.548289, 85.0491, -192.043}, -11.0774},
    {"cmu_daz/02_03.bvh", "hip", 43, 14, 132, 174, 0.00833333, {51.1883, 85.1527, -184.12}, -1.0917},
    {"cmu_asfnames/16_01.bvh", "hip", 31, 7, 96, 322, 0.033333, {1.0534, 17.8153, -16.2679}, 6.2147},
    {"other/bandai2_run_normal_001.bvh", "joint_Root", 22, 5, 132, 68, 0.0333333, {0, 0, 0}, -22.446},
    {"other/bandai1_kick_normal_001.bvh", "joint_Root", 22, 5, 132, 358, 0.0333333, {0, 0, 0}, -16.7771},
    {"other/test_freebvh_mixamo.bvh",
     "mixamorig:Hips",
     55,
     15,
     168,
     69,
     0.0333333,
     {-0.2399, 98.2948, -0.5224},
     -3.8636},
    {"other/test_mocapbank_crlf.bvh", "Hips", 19, 5, 60, 455, 0.033333, {-44.0003, 93.5663, 229.0256}, -7.44},
    {"other/bvhio_example.bvh", "Hips", 18, 5, 57, 2, 0.033333, {8.03, 35.01, 88.36}, 0},
    {"other/test_simple.bvh", "Base", 2, 1, 9, 2, 0.033333333, {0, 0, 0}, 1},
    {"other/testA.bvh", "Hips", 3, 1, 12, 1, 0.041667, {0, 1, 2}, 11},
    {"other/sinusoidal.bvh", "base", 4, 0, 15, 120, 0.016666666666666666, {-3, 6, 5}, 0},
};

void PrintTo(const Fixture& f, std::ostream* os) { *os << f.path; }

class FixtureTest : public ::testing::TestWithParam<Fixture> {};

TEST_P(FixtureTest, LoadsWithManifestCounts) {
  const Fixture& f = GetParam();
  const std::filesystem::path path = kData / f.path;
  const Clip clip = io::read_bvh(path);
  EXPECT_EQ(clip.skeleton.joints.front().name, f.root);
  EXPECT_EQ(clip.skeleton.joints.front().parent, -1);
  EXPECT_EQ(clip.skeleton.joint_count(), f.joints);
  EXPECT_EQ(clip.skeleton.end_site_count(), f.end_sites);
  EXPECT_EQ(clip.skeleton.channel_count(), f.channels);
  EXPECT_EQ(clip.channels(), f.channels);
  EXPECT_EQ(clip.frames(), f.frames);
  EXPECT_EQ(clip.frame_time, f.frame_time);
  EXPECT_EQ(clip.format, motion::Format::Bvh);
  EXPECT_EQ(clip.source, path.string());
  EXPECT_EQ(clip.skeleton.unit, motion::LengthUnit::Unknown);
  EXPECT_TRUE(clip.warnings.empty());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(clip.values(0, i), f.first[i]) << i;
  EXPECT_EQ(clip.values(clip.frames() - 1, clip.channels() - 1), f.last);
  // Parents before children; end sites are leaves named after their joint, with no channels.
  for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j) {
    const Joint& joint = clip.skeleton.joints[j];
    if (j > 0) {
      EXPECT_TRUE(joint.parent >= 0 && joint.parent < static_cast<int>(j)) << joint.name;
    }
    if (joint.end_site) {
      EXPECT_TRUE(joint.channels.empty());
      EXPECT_EQ(joint.name, clip.skeleton.joints[static_cast<std::size_t>(joint.parent)].name + "_End");
      EXPECT_TRUE(clip.skeleton.children(static_cast<int>(j)).empty());
    }
  }
}

TEST_P(FixtureTest, HeaderOnlyParseAgrees) {
  const Fixture& f = GetParam();
  int frames = -1;
  double frame_time = 0;
  const Skeleton skeleton = io::parse_bvh_header(file_text(kData / f.path), f.path, frames, frame_time);
  EXPECT_EQ(frames, f.frames);
  EXPECT_EQ(frame_time, f.frame_time);
  expect_same_skeleton(skeleton, io::read_bvh(kData / f.path).skeleton);
}

TEST_P(FixtureTest, WriteThenReadRoundTrips) {
  const Clip clip = io::read_bvh(kData / GetParam().path);
  const Clip again = io::parse_bvh(write_to_string(clip), "written.bvh");
  expect_same_skeleton(clip.skeleton, again.skeleton);
  EXPECT_EQ(again.frame_time, clip.frame_time);
  expect_values_near(clip.values, again.values);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureTest, ::testing::ValuesIn(kFixtures), [](const auto& info) {
  std::string name = info.param.path;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

// The humanoid CMU skeletons are Y-up: in frame 0 the head is well above the hips and the lowest
// point of the body is a foot or toe.
struct Humanoid {
  const char* path;
  const char* head;
  const char* hips;
};

void PrintTo(const Humanoid& h, std::ostream* os) { *os << h.path; }

class HumanoidTest : public ::testing::TestWithParam<Humanoid> {};

TEST_P(HumanoidTest, FirstFrameIsAPlausiblePose) {
  const Clip clip = io::read_bvh(kData / GetParam().path);
  const motion::ClipPositions positions = motion::forward_kinematics(clip);
  const auto y = [&](int joint) { return positions(0, 3 * joint + 1); };
  const int head = clip.skeleton.find(GetParam().head);
  const int hips = clip.skeleton.find(GetParam().hips);
  ASSERT_GE(head, 0);
  ASSERT_GE(hips, 0);
  int lowest = 0;
  double top = y(0);
  for (int j = 0; j < static_cast<int>(clip.skeleton.joints.size()); ++j) {
    if (y(j) < y(lowest)) lowest = j;
    top = std::max(top, y(j));
  }
  const double height = top - y(lowest);
  EXPECT_GT(height, 0.0);
  EXPECT_GT(y(head) - y(hips), 0.25 * height) << "head " << y(head) << " hips " << y(hips);
  std::string name = clip.skeleton.joints[static_cast<std::size_t>(lowest)].name;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  EXPECT_TRUE(name.find("foot") != std::string::npos || name.find("toe") != std::string::npos) << name;
}

INSTANTIATE_TEST_SUITE_P(
    Cmu, HumanoidTest,
    ::testing::Values(Humanoid{"cmu_mb/01_01.bvh", "Head", "Hips"}, Humanoid{"cmu_mb/05_06.bvh", "Head", "Hips"},
                      Humanoid{"cmu_mb/rest_tpose.bvh", "Head", "Hips"}, Humanoid{"cmu_daz/09_06.bvh", "head", "hip"},
                      Humanoid{"cmu_daz/02_03.bvh", "head", "hip"}, Humanoid{"cmu_asfnames/16_01.bvh", "head", "hip"}),
    [](const auto& info) {
      std::string name = info.param.path;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(BvhReader, MixamoNamesKeepTheirColon) {
  const Clip clip = io::read_bvh(kData / "other/test_freebvh_mixamo.bvh");
  EXPECT_GE(clip.skeleton.find("mixamorig:Spine"), 0);
  EXPECT_GE(clip.skeleton.find("mixamorig:Hips"), 0);
}

TEST(BvhReader, MocapBankChannelsAreZxy) {
  const Clip clip = io::read_bvh(kData / "other/test_mocapbank_crlf.bvh");
  const Joint& root = clip.skeleton.joints.front();
  const std::vector<ChannelKind> expected{ChannelKind::Xposition, ChannelKind::Yposition, ChannelKind::Zposition,
                                          ChannelKind::Zrotation, ChannelKind::Xrotation, ChannelKind::Yrotation};
  EXPECT_EQ(root.channels, expected);
  EXPECT_EQ(root.rotation_order, (std::vector<std::uint8_t>{3, 4, 5}));
}

// ---------------------------------------------------------------------------------------------
// Hand-made texts with known answers.

// A root with 6 channels in YXZ order, a joint with interleaved position channels, a joint with
// "CHANNELS 0" and one with no CHANNELS line; numbers in every spelling the reader accepts.
const std::string kOddText =
    "HIERARCHY\n"
    "ROOT mixamorig:Hips\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"
    "  JOINT mixamorig:Spine\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 4 Xrotation Yposition Zrotation Xposition\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 5 0\n"
    "    }\n"
    "  }\n"
    "  JOINT Static Joint\n"
    "  {\n"
    "    OFFSET 3 0 0\n"
    "    CHANNELS 0\n"
    "    End Site\n"
    "    { OFFSET 1 0 0 }\n"
    "  }\n"
    "  JOINT NoChannelsLine {\n"
    "    OFFSET 0 0 -1.5e-1\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames:\t2\n"
    "Frame Time: .0083333\n"
    "1.5e+01 -2.5E-1 .5 +3 -0 1e2 7. 8 9 10\n"
    "0 0 0 0 0 0 0 0 0 -1e-300\n";

TEST(BvhReader, OddButValidText) {
  const Clip clip = io::parse_bvh(kOddText, "odd.bvh");
  const Skeleton& s = clip.skeleton;
  ASSERT_EQ(s.joints.size(), 6u);
  EXPECT_EQ(s.joint_count(), 4);
  EXPECT_EQ(s.end_site_count(), 2);
  const char* names[] = {"mixamorig:Hips", "mixamorig:Spine",  "mixamorig:Spine_End",
                         "Static Joint",   "Static Joint_End", "NoChannelsLine"};
  const int parents[] = {-1, 0, 1, 0, 3, 0};
  const int first_channels[] = {0, 6, 10, 10, 10, 10};
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(s.joints[j].name, names[j]);
    EXPECT_EQ(s.joints[j].parent, parents[j]) << j;
    EXPECT_EQ(s.joints[j].first_channel, first_channels[j]) << j;
    EXPECT_EQ(s.joints[j].end_site, j == 2 || j == 4) << j;
    EXPECT_TRUE(s.joints[j].axis.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs()));
  }
  EXPECT_EQ(s.joints[0].offset, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.joints[2].offset, Eigen::Vector3d(0, 5, 0));
  EXPECT_EQ(s.joints[4].offset, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(s.joints[5].offset, Eigen::Vector3d(0, 0, -0.15));
  EXPECT_EQ(s.joints[0].rotation_order, (std::vector<std::uint8_t>{3, 4, 5}));
  EXPECT_EQ(s.joints[0].channels[3], ChannelKind::Yrotation);
  EXPECT_EQ(s.joints[1].channels, (std::vector<ChannelKind>{ChannelKind::Xrotation, ChannelKind::Yposition,
                                                            ChannelKind::Zrotation, ChannelKind::Xposition}));
  EXPECT_EQ(s.joints[1].rotation_order, (std::vector<std::uint8_t>{0, 2}));
  EXPECT_TRUE(s.joints[3].channels.empty());
  EXPECT_TRUE(s.joints[5].channels.empty());
  EXPECT_EQ(clip.frame_time, 0.0083333);
  ASSERT_EQ(clip.frames(), 2);
  ASSERT_EQ(clip.channels(), 10);
  const double row0[] = {15, -0.25, 0.5, 3, 0, 100, 7, 8, 9, 10};
  for (int c = 0; c < 10; ++c) EXPECT_EQ(clip.values(0, c), row0[c]) << c;
  EXPECT_EQ(clip.values(1, 9), -1e-300);
  // FK of frame 0, by hand: the root sits at its position channels; the spine's translation is its
  // offset with the Y and X position channels (8, 10) put in, turned by the root's rotation.
  const motion::ClipPositions p = motion::forward_kinematics(clip);
  EXPECT_NEAR(p(0, 0), 15, 1e-12);
  EXPECT_NEAR(p(0, 1), -0.25, 1e-12);
  EXPECT_NEAR(p(0, 2), 0.5, 1e-12);
  const Eigen::Matrix3d root =
      motion::euler_to_matrix(Eigen::Vector3d(motion::deg_to_rad(3), 0, motion::deg_to_rad(100)),
                              motion::EulerOrder{{motion::Axis::Y, motion::Axis::X, motion::Axis::Z}});
  const Eigen::Vector3d spine = Eigen::Vector3d(15, -0.25, 0.5) + root * Eigen::Vector3d(10, 8, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p(0, 3 + i), spine[i], 1e-9);
}

TEST(BvhReader, ExtraFrameLinesAreIgnoredWithAWarning) {
  std::string text = kOddText + "1 2 3 4 5 6 7 8 9 10\n\n  \n1 1 1 1 1 1 1 1 1 1";
  const Clip clip = io::parse_bvh(text, "extra.bvh");
  EXPECT_EQ(clip.frames(), 2);
  EXPECT_EQ(clip.values(1, 9), -1e-300);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0], "2 extra frame line(s) after the declared 2 frames ignored");
  // Trailing blank lines are not frames.
  EXPECT_TRUE(io::parse_bvh(kOddText + "\n\n \t \r\n", "blank.bvh").warnings.empty());
}

TEST(BvhReader, ZeroFrames) {
  std::string text = kOddText.substr(0, kOddText.find("Frames:")) + "Frames: 0\nFrame Time: 0.01\n";
  const Clip clip = io::parse_bvh(text, "none.bvh");
  EXPECT_EQ(clip.frames(), 0);
  EXPECT_EQ(clip.channels(), 10);
}

// ---------------------------------------------------------------------------------------------
// Whitespace: every variant parses exactly like the clean text.

const std::string kClean =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0.5 0 -1\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Chest\n"
    "  {\n"
    "    OFFSET 0 5.25 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 4 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 3\n"
    "Frame Time: 0.0083333\n"
    "0 90 0 0.25 0 0 1 2 3\n"
    "1 90 0 5 0 -0.5 2 3 4\n"
    "2 90 0 10 0 0 3 4 5\n";

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

TEST(BvhReader, WhitespaceVariantsParseIdentically) {
  const Clip clean = io::parse_bvh(kClean, "clean.bvh");
  ASSERT_EQ(clean.frames(), 3);
  const std::vector<std::pair<const char*, std::string>> variants = {
      {"CRLF", replace_all(kClean, "\n", "\r\n")},
      {"lone CR", replace_all(kClean, "\n", "\r")},
      {"tabs", replace_all(replace_all(kClean, "  ", "\t"), " ", "\t")},
      {"blank lines and trailing spaces", replace_all(kClean, "\n", " \t\n\n")},
      {"several spaces", replace_all(kClean, " ", "    ")},
      {"indented frames", replace_all(kClean, "\n0 90", "\n\t 0 90")},
      {"Frames with tab", replace_all(kClean, "Frames: 3", "Frames:\t3")},
      {"Frames with spaces", replace_all(kClean, "Frames: 3", "Frames:    3")},
      {"space before colon", replace_all(kClean, "Frame Time:", "Frame  Time :")},
      {"no leading zero", replace_all(kClean, "0.0083333", ".0083333")},
      {"no final newline", kClean.substr(0, kClean.size() - 1)},
      {"UTF-8 BOM", "\xEF\xBB\xBF" + kClean},
      {"lower-case keywords", replace_all(replace_all(kClean, "End Site", "end site"), "OFFSET", "offset")},
      {"numbers spelled differently", replace_all(replace_all(kClean, " 90 ", " 9e1 "), "0.25", "2.5E-1")},
      {"brace on the joint line", replace_all(kClean, "Chest\n  {", "Chest {")},
      {"form feed and vertical tab", replace_all(kClean, " 0 0 1 2 3", "\f0\v0 1 2 3")},
  };
  for (const auto& [name, text] : variants) {
    SCOPED_TRACE(name);
    expect_same_clip(clean, io::parse_bvh(text, "variant.bvh"));
  }
}

// ---------------------------------------------------------------------------------------------
// Writer.

TEST(BvhWriter, WritesTheStandardLayout) {
  const Clip clip = io::parse_bvh(kClean, "clean.bvh");
  const std::string expected =
      "HIERARCHY\n"
      "ROOT Hips\n"
      "{\n"
      "\tOFFSET 0.5 0 -1\n"
      "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "\tJOINT Chest\n"
      "\t{\n"
      "\t\tOFFSET 0 5.25 0\n"
      "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
      "\t\tEnd Site\n"
      "\t\t{\n"
      "\t\t\tOFFSET 0 4 0\n"
      "\t\t}\n"
      "\t}\n"
      "}\n"
      "MOTION\n"
      "Frames: 3\n"
      "Frame Time: 0.0083333\n"
      "0 90 0 0.25 0 0 1 2 3\n"
      "1 90 0 5 0 -0.5 2 3 4\n"
      "2 90 0 10 0 0 3 4 5\n";
  EXPECT_EQ(write_to_string(clip), expected);
}

TEST(BvhWriter, FixedDecimalsRoundMotionValuesOnly) {
  Clip clip = io::parse_bvh(kClean, "clean.bvh");
  clip.values(1, 3) = 5.123456;   // a rotation
  clip.values(2, 0) = -0.004999;  // a position that rounds to -0.00
  io::BvhWriteOptions options;
  options.decimals = 2;
  const std::string text = write_to_string(clip, options);
  EXPECT_NE(text.find("\tOFFSET 0 5.25 0\n"), std::string::npos);  // offsets keep full precision
  EXPECT_NE(text.find("\n1.00 90.00 0.00 5.12 0.00 -0.50 2.00 3.00 4.00\n"), std::string::npos) << text;
  const Clip back = io::parse_bvh(text, "decimals.bvh");
  EXPECT_DOUBLE_EQ(back.values(1, 3), 5.12);
  EXPECT_DOUBLE_EQ(back.values(2, 0), -0.0);
}

TEST(BvhWriter, FrameSubsetAndFrameTime) {
  const Clip clip = io::read_bvh(kData / "cmu_mb/01_01.bvh");
  const std::vector<int> frames{5, 0, 2751, 5};
  io::BvhWriteOptions options;
  options.frames = &frames;
  options.frame_time = 0.25;
  const Clip subset = io::parse_bvh(write_to_string(clip, options), "subset.bvh");
  ASSERT_EQ(subset.frames(), 4);
  EXPECT_EQ(subset.frame_time, 0.25);
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(subset.values.row(i) == clip.values.row(frames[static_cast<std::size_t>(i)])) << i;

  const std::vector<int> none;
  options.frames = &none;
  EXPECT_EQ(io::parse_bvh(write_to_string(clip, options), "none.bvh").frames(), 0);
  const std::vector<int> outside{0, 2752};
  options.frames = &outside;
  EXPECT_THROW(write_to_string(clip, options), std::out_of_range);
}

TEST(BvhWriter, WritesAFile) {
  const Clip clip = io::parse_bvh(kOddText, "odd.bvh");
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "mocapkf_bvh_writer_test.bvh";
  io::write_bvh_file(clip, path);
  const Clip again = io::read_bvh(path);
  std::filesystem::remove(path);
  // Whitespace in names becomes '_' (as Blender's importer does), so other tools read one word.
  EXPECT_EQ(again.skeleton.joints[3].name, "Static_Joint");
  EXPECT_EQ(again.skeleton.joints[4].name, "Static_Joint_End");
  // Joints with fewer than 3 rotation channels are written with 3, holding the same rotation.
  EXPECT_EQ(again.skeleton.joints[1].channels,
            (std::vector<ChannelKind>{ChannelKind::Yposition, ChannelKind::Xposition, ChannelKind::Zrotation,
                                      ChannelKind::Yrotation, ChannelKind::Xrotation}));
  const motion::ClipPositions a = motion::forward_kinematics(clip);
  const motion::ClipPositions b = motion::forward_kinematics(again);
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(io::write_bvh_file(clip, kData / "no_such_dir" / "x.bvh"), std::runtime_error);
}

// An ASF-like skeleton: a root composing ZYX from XYZ-listed channels, a bone with an axis, a
// 1-dof bone and a 0-dof bone with an axis. None can be written as is.
Clip asf_like_clip() {
  Clip clip;
  auto add = [&](const char* name, int parent, Eigen::Vector3d offset, std::vector<ChannelKind> channels,
                 std::vector<std::uint8_t> order, Eigen::Quaterniond axis, bool end_site = false) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.rotation_order = std::move(order);
    j.axis = axis;
    j.end_site = end_site;
    clip.skeleton.joints.push_back(std::move(j));
  };
  using C = ChannelKind;
  const Eigen::Quaterniond none = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Quaterniond twist(Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.2, 0.3, 1).normalized()));
  add("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Xrotation, C::Yrotation, C::Zrotation},
      {5, 4, 3}, none);
  add("femur", 0, {1, -2, 0.5}, {C::Xrotation, C::Yrotation, C::Zrotation}, {0, 1, 2}, tilt);
  add("tibia", 1, {0, -4, 0}, {C::Xrotation}, {0}, none);
  add("foot", 2, {0, -4, 0.2}, {}, {}, twist);
  add("foot_End", 3, {0, 0, 1.5}, {}, {}, none, true);
  add("spine", 0, {0, 1, 0}, {C::Zrotation, C::Xrotation, C::Yrotation}, {0, 1, 2}, none);
  add("head", 5, {0, 3, 0}, {C::Xrotation, C::Zrotation}, {1, 0}, twist);  // 2-dof, Z before X
  clip.skeleton.assign_channel_columns();
  const int frames = 40;
  clip.values.resize(frames, clip.skeleton.channel_count());
  for (int t = 0; t < frames; ++t) {
    const double s = 0.1 * t;
    const double row[] = {s,
                          2 + s,
                          -s,  // root position
                          10 * std::sin(s),
                          20 * std::cos(s),
                          30 + 40 * s,  // root X, Y, Z
                          15 * std::sin(2 * s),
                          -30 + 5 * s,
                          25,             // femur
                          150 + 1.5 * t,  // tibia X: crosses 180°
                          5 * s,
                          -10,
                          3 * s,  // spine
                          70 * std::sin(s),
                          20 - s};  // head X, Z
    clip.values.row(t) = Eigen::Map<const Eigen::RowVectorXd>(row, 15);
  }
  clip.frame_time = 1.0 / 120;
  return clip;
}

TEST(BvhWriter, InexpressibleJointsKeepTheirForwardKinematics) {
  const Clip clip = asf_like_clip();
  const Clip again = io::parse_bvh(write_to_string(clip), "asf.bvh");
  using C = ChannelKind;
  const std::vector<ChannelKind> zyx{C::Zrotation, C::Yrotation, C::Xrotation};
  const Skeleton& s = again.skeleton;
  ASSERT_EQ(s.joints.size(), 7u);
  // Depth-first order: spine and head come after the leg.
  EXPECT_EQ(s.joints[0].channels, (std::vector<ChannelKind>{C::Xposition, C::Yposition, C::Zposition, C::Zrotation,
                                                            C::Yrotation, C::Xrotation}));
  for (int j : {1, 2, 3, 6}) EXPECT_EQ(s.joints[static_cast<std::size_t>(j)].channels, zyx) << j;
  EXPECT_EQ(s.joints[5].channels, clip.skeleton.joints[5].channels);  // spine is written as is
  EXPECT_EQ(s.joints[4].name, "foot_End");
  EXPECT_EQ(s.joints[4].end_site, true);

  const motion::ClipPositions a = motion::forward_kinematics(clip);
  const motion::ClipPositions b = motion::forward_kinematics(again);
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6);
  for (int t = 0; t < clip.frames(); ++t) {
    // The root composed Z·Y·X already: its angles come out unchanged (|Y| < 90°).
    EXPECT_NEAR(again.values(t, 3), clip.values(t, 5), 1e-6) << t;
    EXPECT_NEAR(again.values(t, 4), clip.values(t, 4), 1e-6) << t;
    EXPECT_NEAR(again.values(t, 5), clip.values(t, 3), 1e-6) << t;
    // The 1-dof tibia is a pure X rotation, kept continuous through 180° rather than wrapping.
    const int tibia = s.joints[2].first_channel;
    EXPECT_NEAR(again.values(t, tibia), 0.0, 1e-6) << t;
    EXPECT_NEAR(again.values(t, tibia + 1), 0.0, 1e-6) << t;
    EXPECT_NEAR(again.values(t, tibia + 2), 150 + 1.5 * t, 1e-6) << t;
    // The 0-dof foot rotates by nothing whatever its axis.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(again.values(t, s.joints[3].first_channel + c), 0.0, 1e-6);
  }
  // Local rotations (quaternions) agree joint by joint.
  for (int t = 0; t < clip.frames(); ++t)
    for (int j : {0, 1, 2, 3, 5, 6}) {
      const auto qa =
          motion::local_quaternion(clip.skeleton.joints[static_cast<std::size_t>(j)], clip.values.row(t).data());
      const auto qb = motion::local_quaternion(s.joints[static_cast<std::size_t>(j)], again.values.row(t).data());
      EXPECT_LT(motion::quaternion_angle(qa, qb), 1e-7) << t << " " << j;
    }
}

TEST(BvhWriter, GeneralSkeletonIsWrittenDepthFirst) {
  // Joints listed breadth-first (as an ASF hierarchy may be): the written file nests children.
  Clip clip;
  auto add = [&](const char* name, int parent) {
    add_zxy_joint(clip, name, parent, Eigen::Vector3d(parent + 1.0, 1, 0));
  };
  add("root", -1);
  add("left", 0);
  add("right", 0);
  add("left2", 1);
  add("right2", 2);
  clip.skeleton.assign_channel_columns();
  clip.values = motion::ChannelMatrix::Zero(2, 15);
  for (int c = 0; c < 15; ++c) clip.values(1, c) = c;
  const Clip again = io::parse_bvh(write_to_string(clip), "general.bvh");
  const char* order[] = {"root", "left", "left2", "right", "right2"};
  for (int j = 0; j < 5; ++j) EXPECT_EQ(again.skeleton.joints[static_cast<std::size_t>(j)].name, order[j]);
  EXPECT_EQ(again.skeleton.joints[2].parent, 1);
  EXPECT_EQ(again.skeleton.joints[4].parent, 3);
  // right's values (columns 6..8 in the clip) now follow left2's.
  EXPECT_EQ(again.values(1, 9), 6);
  EXPECT_EQ(again.values(1, 6), 9);
  const motion::ClipPositions a = motion::forward_kinematics(clip);
  const motion::ClipPositions b = motion::forward_kinematics(again);
  // Same positions per joint name.
  for (int j = 0; j < 5; ++j) {
    const int k = again.skeleton.find(clip.skeleton.joints[static_cast<std::size_t>(j)].name);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a(1, 3 * j + i), b(1, 3 * k + i), 1e-9);
  }
}

TEST(BvhWriter, NamesThatCollideAsWordsGetUniqueSuffixesAndReadBack) {
  // `Left Arm` and `Left_Arm` are two joints to the reader but one BVH word: the file written
  // before the fix held `Left_Arm` twice and no reader (ours included) accepted it.
  Clip clip;
  auto add = [&](const char* name, int parent) {
    add_zxy_joint(clip, name, parent, Eigen::Vector3d(0, parent + 2.0, 0));
  };
  add("Hips", -1);
  add("Left Arm", 0);
  add("Left_Arm", 1);
  add("", 2);          // no name: joint<index>
  add("joint3 x", 0);  // becomes joint3_x
  add("joint3_x", 0);  // a valid name is kept; the renamed one above moves aside
  add("a{b}", 0);
  clip.skeleton.assign_channel_columns();
  clip.values = motion::ChannelMatrix::Zero(2, 21);
  for (int c = 0; c < 21; ++c) clip.values(1, c) = 3.0 * c;

  const std::vector<std::string> expected{"Hips", "Left_Arm_2", "Left_Arm", "joint3", "joint3_x_2", "joint3_x", "a_b_"};
  EXPECT_EQ(io::bvh_joint_names(clip.skeleton), expected);
  const std::vector<io::RenamedJoint> renamed = io::bvh_renamed_joints(clip.skeleton);
  ASSERT_EQ(renamed.size(), 4u);
  EXPECT_EQ(renamed[0].joint, 1);
  EXPECT_EQ(renamed[0].name, "Left Arm");
  EXPECT_EQ(renamed[0].written, "Left_Arm_2");
  EXPECT_EQ(renamed[1].written, "joint3");
  EXPECT_EQ(renamed[2].name, "joint3 x");
  EXPECT_EQ(renamed[2].written, "joint3_x_2");
  EXPECT_EQ(renamed[3].written, "a_b_");

  const Clip again = io::parse_bvh(write_to_string(clip), "names.bvh");
  ASSERT_EQ(again.skeleton.joints.size(), clip.skeleton.joints.size());
  // Depth first: Hips, Left Arm, Left_Arm, "", then the siblings in order.
  const char* order[] = {"Hips", "Left_Arm_2", "Left_Arm", "joint3", "joint3_x_2", "joint3_x", "a_b_"};
  for (std::size_t j = 0; j < 7; ++j) EXPECT_EQ(again.skeleton.joints[j].name, order[j]) << j;
  EXPECT_TRUE(again.values.isApprox(clip.values, 1e-12));
  // Names the writer keeps are unchanged, and a clean skeleton renames nothing.
  EXPECT_TRUE(io::bvh_renamed_joints(again.skeleton).empty());
}

TEST(BvhWriter, RejectsSkeletonsBvhCannotHold) {
  Clip clip = asf_like_clip();
  clip.skeleton.joints[5].parent = -1;  // a second root
  EXPECT_THROW(write_to_string(clip), std::invalid_argument);
  Clip empty;
  EXPECT_THROW(write_to_string(empty), std::invalid_argument);
}

}  // namespace
