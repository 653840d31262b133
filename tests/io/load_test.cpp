// The loader: extension dispatch and AMC ↔ ASF pairing, in throw-away directories.
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "io/bvh.hpp"
#include "io/load.hpp"
#include "io/parse_error.hpp"
#include "motion/fk.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mocapkf;
using io::ParseError;
using Kind = ParseError::Kind;

const fs::path kData = MOCAPKF_TEST_DATA;

using mocapkf::testing::TempDir;

template <typename F>
ParseError error_of(F&& f) {
  return mocapkf::testing::error_of<ParseError>(std::forward<F>(f));
}

TEST(PairingTest, SubjectNumberAsf) {
  TempDir dir;
  dir.touch("07.asf");
  dir.touch("08.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "07_03.amc"), dir.path() / "07.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "08_11-jump.amc"), dir.path() / "08.asf");
}

TEST(PairingTest, SubjectNumberWithSuffixAsf) {
  TempDir dir;
  dir.touch("09-run.asf");
  dir.touch("10-walk.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "09_06-run.amc"), dir.path() / "09-run.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "10_01.amc"), dir.path() / "10-walk.asf");
}

TEST(PairingTest, ExactSubjectBeatsSuffixedAndLeadingZerosMatch) {
  TempDir dir;
  dir.touch("09-run.asf");
  dir.touch("09.asf");
  dir.touch("5.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "09_06.amc"), dir.path() / "09.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "05_01.amc"), dir.path() / "5.asf");
}

TEST(PairingTest, SameNameAsfComesFirst) {
  TempDir dir;
  dir.touch("walk.asf");
  dir.touch("other.asf");
  EXPECT_EQ(io::find_asf_for(dir.path() / "walk.amc"), dir.path() / "walk.asf");
}

TEST(PairingTest, OnlyAsfInTheFolder) {
  TempDir dir;
  dir.touch("skeleton.ASF");  // extension case does not matter
  EXPECT_EQ(io::find_asf_for(dir.path() / "05_01.amc"), dir.path() / "skeleton.ASF");
  EXPECT_EQ(io::find_asf_for(dir.path() / "walk.amc"), dir.path() / "skeleton.ASF");
}

TEST(PairingTest, NoAsfIsMissingSkeleton) {
  TempDir dir;
  dir.touch("07_01.amc");
  const ParseError e = error_of([&] { io::find_asf_for(dir.path() / "07_01.amc"); });
  EXPECT_EQ(e.kind(), Kind::MissingSkeleton);
  const std::string what = e.what();
  EXPECT_NE(what.find("07_01.amc"), std::string::npos) << what;
  EXPECT_NE(what.find("07.asf"), std::string::npos) << what;
  EXPECT_NE(what.find("07-*.asf"), std::string::npos) << what;
}

TEST(PairingTest, SeveralUnrelatedAsfIsMissingSkeleton) {
  TempDir dir;
  dir.touch("a.asf");
  dir.touch("b.asf");
  const ParseError e = error_of([&] { io::find_asf_for(dir.path() / "07_01.amc"); });
  EXPECT_EQ(e.kind(), Kind::MissingSkeleton);
  EXPECT_NE(std::string(e.what()).find("a.asf, b.asf"), std::string::npos) << e.what();
}

TEST(PairingTest, AmbiguousSubjectIsMissingSkeleton) {
  TempDir dir;
  dir.touch("09-a.asf");
  dir.touch("09-b.asf");
  const ParseError e = error_of([&] { io::find_asf_for(dir.path() / "09_01.amc"); });
  EXPECT_EQ(e.kind(), Kind::MissingSkeleton);
  EXPECT_NE(std::string(e.what()).find("ambiguous"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("09-a.asf, 09-b.asf"), std::string::npos) << e.what();
}

TEST(PairingTest, RealFixtureFolder) {
  const fs::path folder = kData / "cmu_asfamc";
  EXPECT_EQ(io::find_asf_for(folder / "01_01.amc"), folder / "01.asf");
  EXPECT_EQ(io::find_asf_for(folder / "09_06-run.amc"), folder / "09-run.asf");
}

TEST(FormatTest, ByExtensionCaseInsensitive) {
  EXPECT_EQ(io::format_of("a/b.bvh"), motion::Format::Bvh);
  EXPECT_EQ(io::format_of("B.BVH"), motion::Format::Bvh);
  EXPECT_EQ(io::format_of("01_01.amc"), motion::Format::AsfAmc);
  EXPECT_EQ(io::format_of("01_01.Amc"), motion::Format::AsfAmc);
  EXPECT_EQ(io::format_of("01.asf"), motion::Format::Unknown);
  EXPECT_EQ(io::format_of("notes.txt"), motion::Format::Unknown);
  EXPECT_EQ(io::format_of("noext"), motion::Format::Unknown);
}

TEST(LoadTest, AmcIsPairedAndRead) {
  const motion::Clip clip = io::load_clip(kData / "cmu_asfamc" / "09_06-run.amc");
  EXPECT_EQ(clip.format, motion::Format::AsfAmc);
  EXPECT_EQ(clip.frames(), 141);
  EXPECT_EQ(clip.channels(), 62);
}

TEST(LoadTest, UppercaseAmcExtension) {
  TempDir dir;
  dir.copy(kData / "cmu_asfamc" / "09-run.asf", "09-run.asf");
  const fs::path amc = dir.copy(kData / "cmu_asfamc" / "09_06-run.amc", "09_06.AMC");
  EXPECT_EQ(io::load_clip(amc).frames(), 141);
}

TEST(LoadTest, ExplicitAsfOverridesPairing) {
  TempDir dir;  // no .asf here: pairing alone would fail
  const fs::path amc =
      dir.touch("motion.amc", ":DEGREES\n1\nroot 0 0 0 0 0 0\nup 5\nside 1 2\n2\nroot 0 0 0 0 0 0\nup 6\nside 1 2\n");
  EXPECT_EQ(error_of([&] { io::load_clip(amc); }).kind(), Kind::MissingSkeleton);
  io::LoadOptions options;
  options.asf = fs::path(MOCAPKF_ERROR_CORPUS) / "asfamc" / "tiny.asf";
  const motion::Clip clip = io::load_clip(amc, options);
  EXPECT_EQ(clip.frames(), 2);
  EXPECT_EQ(clip.values(1, 6), 6.0);
}

TEST(LoadTest, AsfAloneIsUnknownFormatSayingWhy) {
  const ParseError e = error_of([] { io::load_clip(kData / "cmu_asfamc" / "01.asf"); });
  EXPECT_EQ(e.kind(), Kind::UnknownFormat);
  EXPECT_NE(std::string(e.what()).find("skeleton"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(".amc"), std::string::npos) << e.what();
}

TEST(LoadTest, OtherExtensionIsUnknownFormat) {
  EXPECT_EQ(error_of([] { io::load_clip(kData / "README.md"); }).kind(), Kind::UnknownFormat);
}

TEST(LoadTest, MissingFileIsUnreadable) {
  const ParseError e = error_of([] { io::load_clip(kData / "cmu_asfamc" / "99_99.amc"); });
  EXPECT_EQ(e.kind(), Kind::Unreadable);
  EXPECT_NE(std::string(e.what()).find("99_99.amc"), std::string::npos);
  EXPECT_EQ(error_of([] { io::load_clip(kData / "nowhere.bvh"); }).kind(), Kind::Unreadable);
}

TEST(LoadTest, BvhGoesToTheBvhReader) {
  const motion::Clip clip = io::load_clip(kData / "cmu_mb" / "01_01.bvh");
  EXPECT_EQ(clip.format, motion::Format::Bvh);
  EXPECT_EQ(clip.frames(), 2752);  // 2752 data lines (fixture README)
  EXPECT_EQ(clip.channels(), 96);
}

}  // namespace

TEST(LoadTest, CmuConversionsKeepingAsfBonesAreInAsfUnits) {
  for (const char* file : {"cmu_mb/05_06.bvh", "cmu_asfnames/16_01.bvh"}) {
    const motion::Clip clip = io::load_clip(kData / file);
    EXPECT_EQ(clip.skeleton.unit, motion::LengthUnit::AsfInchOver045) << file;
    EXPECT_DOUBLE_EQ(clip.skeleton.unit_to_cm, 2.54 / 0.45) << file;
    // 23.9–25.6 units ≈ 135–145 cm: a plausible standing height for the rest pose.
    const double cm = motion::skeleton_height(clip.skeleton) * clip.skeleton.unit_to_cm;
    EXPECT_GT(cm, 120.0) << file;
    EXPECT_LT(cm, 200.0) << file;
  }
  // Other skeletons declare no unit, and the reader alone never guesses.
  EXPECT_EQ(io::load_clip(kData / "cmu_daz/09_06.bvh").skeleton.unit, motion::LengthUnit::Unknown);
  EXPECT_EQ(io::load_clip(kData / "other/bandai2_run_normal_001.bvh").skeleton.unit, motion::LengthUnit::Unknown);
  EXPECT_EQ(io::read_bvh(kData / "cmu_mb/05_06.bvh").skeleton.unit, motion::LengthUnit::Unknown);
}

TEST(InsertedPose, CgspeedConversionsAndCleanClips) {
  const std::string data = MOCAPKF_TEST_DATA;
  // DAZ: frame 0 the rest pose, frames 1–4 blending out of it (their steps 8–9, 8, 5 and 2× the
  // clip's median), the motion proper from frame 5.
  for (const char* daz : {"/cmu_daz/02_03.bvh", "/cmu_daz/09_06.bvh"}) {
    const mocapkf::motion::InsertedPose p = mocapkf::motion::detect_inserted_pose(mocapkf::io::load_clip(data + daz));
    EXPECT_EQ(p.tpose_frames, 1) << daz;
    EXPECT_EQ(p.blend_frames, 4) << daz;
  }
  // MB: a T-pose, then straight into the motion.
  const mocapkf::motion::InsertedPose mb =
      mocapkf::motion::detect_inserted_pose(mocapkf::io::load_clip(data + "/cmu_mb/01_01.bvh"));
  EXPECT_EQ(mb.tpose_frames, 1);
  EXPECT_EQ(mb.blend_frames, 0);
  // No inserted pose: a re-saved MB file, an ASF-named BVH, the AMC, other rigs.
  for (const char* clean : {"/cmu_mb/05_06.bvh", "/cmu_asfnames/16_01.bvh", "/cmu_asfamc/09_06-run.amc",
                            "/other/bandai1_kick_normal_001.bvh", "/other/test_mocapbank_crlf.bvh"})
    EXPECT_EQ(mocapkf::motion::detect_inserted_pose(mocapkf::io::load_clip(data + clean)).skipped(), 0) << clean;
}
