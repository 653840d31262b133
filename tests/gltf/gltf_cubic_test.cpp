// The CUBICSPLINE export: what a glTF player computes from the written tangents against our own
// cubic rebuild (--interp cubic) of the same keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "analysis/analyse.hpp"
#include "eval/metrics.hpp"
#include "eval/reconstruct.hpp"
#include "gltf/animation.hpp"
#include "gltf/cubic_animation.hpp"
#include "gltf/writer.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"

namespace mocapkf {
namespace {

const std::filesystem::path kData = MOCAPKF_TEST_DATA;

std::vector<int> every(int step, int frames) {
  std::vector<int> keys;
  for (int t = 0; t < frames; t += step) keys.push_back(t);
  if (keys.back() != frames - 1) keys.push_back(frames - 1);
  return keys;
}

double max_difference(const motion::ClipPositions& a, const motion::ClipPositions& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// BVH joints have three rotation channels about an Euler order: the file plays our cubic rebuild,
// and its error is the one extract reports for --interp cubic.
TEST(GltfCubic, CubicSplinePlaysTheCubicRebuildOfBvhClips) {
  for (const char* file : {"cmu_mb/01_01.bvh", "cmu_daz/09_06.bvh", "other/test_mocapbank_crlf.bvh"}) {
    int first = 0;
    const motion::Clip clip = analysis::analysed_frames(io::load_clip(kData / file), false, first);
    const double height = motion::skeleton_height(clip.skeleton);
    const std::vector<int> keys = every(13, clip.frames());
    const gltf::Animation animation = gltf::cubic_animation(clip, keys, first);
    EXPECT_EQ(animation.sampling, gltf::Sampling::CubicSpline);
    motion::Clip rebuilt = clip;
    rebuilt.values = eval::reconstruct(clip, keys, eval::Interpolation::Cubic);
    const motion::ClipPositions original = motion::forward_kinematics(clip);
    const motion::ClipPositions played = gltf::played_positions(clip.skeleton, animation, clip.frames());
    EXPECT_LT(max_difference(played, motion::forward_kinematics(rebuilt)), 1e-6 * height) << file;
    // The tangents matter: zero tangents (key_animation's) play something else.
    const gltf::Animation flat = gltf::key_animation(clip, keys, first, gltf::Sampling::CubicSpline);
    EXPECT_GT(max_difference(gltf::played_positions(clip.skeleton, flat, clip.frames()), played), 1e-3 * height)
        << file;

    const eval::Metrics m = eval::measure(clip, original, keys, eval::Interpolation::Cubic, height);
    const gltf::PlaybackError e = gltf::playback_error(clip, animation);
    EXPECT_GT(m.pos_max, 0.0) << file;
    EXPECT_NEAR(e.mean, m.pos_mean, 1e-6 * height) << file;
    EXPECT_NEAR(e.max, m.pos_max, 1e-6 * height) << file;
  }
}

// ASF: the bone axis C conjugates values and tangents alike. Joints with one rotation channel and
// three are exact; those with two (lhand, lfoot, lthumb: a product of two cubic curves) are
// matched at the keys and in their end slopes, and the rest of the gap (at the joints below them,
// keys every 6 frames) is bounded here.
TEST(GltfCubic, AsfKeysAreExactAndTheTwoChannelGapIsSmall) {
  io::LoadOptions load;
  load.asf = kData / "cmu_asfamc/09-run.asf";
  const motion::Clip clip = io::load_clip(kData / "cmu_asfamc/09_06-run.amc", load);
  const double height = motion::skeleton_height(clip.skeleton);
  const std::vector<int> keys = every(6, clip.frames());
  const gltf::Animation animation = gltf::cubic_animation(clip, keys, 0);
  motion::Clip rebuilt = clip;
  rebuilt.values = eval::reconstruct(clip, keys, eval::Interpolation::Cubic);
  const motion::ClipPositions expected = motion::forward_kinematics(rebuilt);
  const motion::ClipPositions played = gltf::played_positions(clip.skeleton, animation, clip.frames());
  const motion::ClipPositions original = motion::forward_kinematics(clip);
  for (const int k : keys)
    EXPECT_LT((played.row(k) - original.row(k)).cwiseAbs().maxCoeff(), 1e-9 * height) << "key " << k;
  const double gap = max_difference(played, expected);
  // Measured: 0.78 mm at most (ltoes_End, below lfoot's rx rz), 0.59 mm at ltoes; 1 mm in metres.
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap * gltf::metres_per_unit(clip.skeleton), 1e-3);
  const eval::Metrics m = eval::measure(clip, original, keys, eval::Interpolation::Cubic, height);
  const gltf::PlaybackError e = gltf::playback_error(clip, animation);
  EXPECT_NEAR(e.mean, m.pos_mean, 1e-4 * height);
  EXPECT_NEAR(e.max, m.pos_max, 1e-3 * height);
}

}  // namespace
}  // namespace mocapkf
