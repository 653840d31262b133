// The blend-in count through the index: `mocapkf index` stores it next to
// first_frame, and `show` (text and --json) and `query --json` report it. A hand-made clip whose
// blend-in is known by construction, and the real DAZ clip with its 4-frame blend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/bvh.hpp"
#include "motion/clip.hpp"
#include "support/cli.hpp"
#include "support/rigs.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;
using mocapkf::testing::run_cli;
using mocapkf::testing::TempDir;

namespace {

const fs::path kData = MOCAPKF_TEST_DATA;

// The MB rig at rest in frame 0, blending into its motion over frames 1–3 (weights ¼, ½, ¾),
// the motion proper from frame 4: a T-pose frame and a 3-frame blend-in, 4 frames left out.
mocapkf::motion::Clip blend_clip() {
  mocapkf::motion::Clip clip;
  clip.skeleton = mocapkf::testing::make_skeleton(mocapkf::testing::mb_rig());
  clip.frame_time = 1.0 / 120.0;
  const int frames = 240;
  clip.values = mocapkf::motion::ChannelMatrix::Zero(frames, clip.skeleton.channel_count());
  for (int t = 0; t < frames; ++t) {
    clip.values(t, 1) = 100.0;  // Hips Yposition
    const double weight = std::min(1.0, t / 4.0);
    for (int c = 3; c < clip.skeleton.channel_count(); ++c)
      clip.values(t, c) = weight * (20.0 + 0.5 * c + 8.0 * std::sin(0.05 * t + c));
  }
  return clip;
}

class BlendIndex : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("blend_index_test");
    const fs::path library = dir_->path() / "library";
    fs::create_directories(library);
    mocapkf::io::write_bvh_file(blend_clip(), library / "handmade_blend.bvh");
    fs::copy_file(kData / "cmu_daz/09_06.bvh", library / "09_06.bvh");
    const auto r = run_cli({"index", library.string(), "--db", db().string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path db() { return dir_->path() / "index.sqlite"; }
  static nlohmann::json show_json(const std::string& clip) {
    const auto r = run_cli({"show", clip, "--db", db().string(), "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  static inline TempDir* dir_ = nullptr;
};

}  // namespace

TEST_F(BlendIndex, TheHandMadeClipsBlendInIsDetectedAsBuilt) {
  const mocapkf::motion::InsertedPose p = mocapkf::motion::detect_inserted_pose(blend_clip());
  EXPECT_EQ(p.tpose_frames, 1);
  EXPECT_EQ(p.blend_frames, 3);
}

TEST_F(BlendIndex, ShowJsonGivesTheBlendInNextToFirstFrame) {
  const nlohmann::json hand = show_json("handmade_blend.bvh");
  EXPECT_EQ(hand["first_frame"], 4);
  EXPECT_EQ(hand["blend_frames"], 3);
  EXPECT_EQ(hand["analysed_frames"], 240 - 4);
  const nlohmann::json daz = show_json("09_06.bvh");  // frame 0 the T-pose, frames 1–4 its blend
  EXPECT_EQ(daz["first_frame"], 5);
  EXPECT_EQ(daz["blend_frames"], 4);
}

TEST_F(BlendIndex, ShowTextAndQueryJsonSayItToo) {
  const auto text = run_cli({"show", "handmade_blend.bvh", "--db", db().string()});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("from frame 4\n  left out      inserted T-pose frame 0 and its 3-frame blend-in\n"),
            std::string::npos)
      << text.out;
  const auto query = run_cli({"query", "--db", db().string(), "--json"});
  ASSERT_EQ(query.exit_code, 0) << query.err;
  const nlohmann::json clips = nlohmann::json::parse(query.out);
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_EQ(clips[0]["path"], "09_06.bvh");
  EXPECT_EQ(clips[0]["blend_frames"], 4);
  EXPECT_EQ(clips[1]["path"], "handmade_blend.bvh");
  EXPECT_EQ(clips[1]["first_frame"], 4);
  EXPECT_EQ(clips[1]["blend_frames"], 3);
}
