// The glTF export: the key animation (what a glTF player computes between keys) against our own
// FK and rebuilds, and the .glb container read back with tinygltf.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "analysis/analyse.hpp"
#include "eval/reconstruct.hpp"
#include "gltf/animation.hpp"
#include "gltf/writer.hpp"
#include "io/load.hpp"
#include "motion/fk.hpp"
#include "support/rigs.hpp"

namespace mocapkf {
namespace {

const std::filesystem::path kData = MOCAPKF_TEST_DATA;

motion::Clip analysed(const std::filesystem::path& file, int& first_frame) {
  return analysis::analysed_frames(io::load_clip(kData / file), false, first_frame);
}

tinygltf::Model load_glb(const std::string& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned>(bytes.size()));
  EXPECT_TRUE(ok) << err;
  return model;
}

std::vector<float> floats(const tinygltf::Model& model, int accessor_index) {
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor_index)];
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const int width = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  std::vector<float> out(a.count * static_cast<std::size_t>(width));
  std::memcpy(out.data(), model.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset,
              out.size() * sizeof(float));
  return out;
}

double max_difference(const motion::ClipPositions& a, const motion::ClipPositions& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// DAZ 09_06: a T-pose and a 4-frame blend-in left out, so analysed frame k is file frame k + 5.
TEST(GltfWriter, SamplersHoldExactlyTheKeyTimesOnTheFilesTimeline) {
  int first = 0;
  const motion::Clip clip = analysed("cmu_daz/09_06.bvh", first);
  ASSERT_EQ(first, 5);
  const std::vector<int> keys{0, 7, 40, 41, 90, clip.frames() - 1};
  const gltf::Animation animation = gltf::key_animation(clip, keys, first);
  const tinygltf::Model model = load_glb(gltf::glb_bytes(clip.skeleton, animation));
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& a = model.animations.front();
  ASSERT_FALSE(a.samplers.empty());
  std::set<std::string> paths;
  for (const tinygltf::AnimationSampler& s : a.samplers) {
    EXPECT_EQ(s.interpolation, "LINEAR");
    const std::vector<float> times = floats(model, s.input);
    ASSERT_EQ(times.size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
      EXPECT_EQ(times[i], static_cast<float>((keys[i] + 5) * clip.frame_time)) << "key " << i;
    EXPECT_EQ(model.accessors[static_cast<std::size_t>(s.output)].count, keys.size());
  }
  // One rotation channel per joint with rotation channels, one translation per joint with
  // position channels (DAZ: every joint has 6 channels).
  int rotating = 0, moving = 0;
  for (const motion::Joint& j : clip.skeleton.joints) {
    rotating += j.rotation_channel_count() > 0;
    moving += j.position_channel_count() > 0;
  }
  EXPECT_EQ(static_cast<int>(a.channels.size()), rotating + moving);
  // 9.0 s of a 0.00833 s file frame at key 0 = file frame 5.
  EXPECT_NEAR(animation.times.front(), 5 * clip.frame_time, 1e-12);
}

// Nodes are the joints in joint order (end sites included), with the rest offsets in metres, the
// hierarchy, a skin over all of them whose inverse bind matrices undo the rest pose, and a mesh.
TEST(GltfWriter, NodesSkinAndMeshFollowTheSkeleton) {
  int first = 0;
  const motion::Clip clip = analysed("cmu_mb/01_01.bvh", first);
  ASSERT_GT(clip.skeleton.unit_to_cm, 0.0);
  const double scale = clip.skeleton.unit_to_cm / 100.0;
  EXPECT_DOUBLE_EQ(gltf::metres_per_unit(clip.skeleton), scale);
  const gltf::Animation animation = gltf::key_animation(clip, {0, 100, clip.frames() - 1}, first);
  gltf::GlbSummary summary;
  const tinygltf::Model model = load_glb(gltf::glb_bytes(clip.skeleton, animation, &summary));
  const auto n = clip.skeleton.joints.size();
  ASSERT_EQ(model.nodes.size(), n + 1);
  EXPECT_EQ(summary.nodes, static_cast<int>(n));
  const motion::FramePositions rest = motion::rest_positions(clip.skeleton);
  const std::vector<float> ibm = floats(model, model.skins.at(0).inverseBindMatrices);
  ASSERT_EQ(model.skins[0].joints.size(), n);
  for (std::size_t j = 0; j < n; ++j) {
    const motion::Joint& joint = clip.skeleton.joints[j];
    const tinygltf::Node& node = model.nodes[j];
    EXPECT_EQ(node.name, joint.name);
    ASSERT_EQ(node.translation.size(), 3u);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(node.translation[static_cast<std::size_t>(c)], joint.offset[c] * scale, 1e-12);
    for (const int child : node.children)
      EXPECT_EQ(clip.skeleton.joints[static_cast<std::size_t>(child)].parent, static_cast<int>(j));
    // Column-major: the translation column undoes the rest position.
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(ibm[16 * j + 12 + static_cast<std::size_t>(c)], -rest(c, static_cast<Eigen::Index>(j)) * scale, 1e-5);
  }
  EXPECT_EQ(model.nodes[n].mesh, 0);
  EXPECT_EQ(model.nodes[n].skin, 0);
  EXPECT_EQ(model.scenes.at(0).nodes.size(), 2u);  // the root joint and the mesh node
}

// glTF LINEAR is slerp (shortest arc) and lerp: for joints of three rotation channels it plays
// exactly our slerp rebuild, positions through FK included.
TEST(GltfAnimation, LinearPlaysTheSlerpRebuildOfBvhClips) {
  for (const char* file : {"cmu_mb/01_01.bvh", "cmu_daz/09_06.bvh", "other/test_mocapbank_crlf.bvh"}) {
    int first = 0;
    const motion::Clip clip = analysed(file, first);
    std::vector<int> keys;
    for (int t = 0; t < clip.frames(); t += 13) keys.push_back(t);
    if (keys.back() != clip.frames() - 1) keys.push_back(clip.frames() - 1);
    const gltf::Animation animation = gltf::key_animation(clip, keys, first);
    motion::Clip rebuilt = clip;
    rebuilt.values = eval::reconstruct(clip, keys, eval::Interpolation::Slerp);
    const motion::ClipPositions expected = motion::forward_kinematics(rebuilt);
    const motion::ClipPositions played = gltf::played_positions(clip.skeleton, animation, clip.frames());
    EXPECT_LT(max_difference(played, expected), 1e-6 * motion::skeleton_height(clip.skeleton)) << file;
    // And the rebuild is not the original (the comparison can fail).
    EXPECT_GT(max_difference(played, motion::forward_kinematics(clip)), 1e-3 * motion::skeleton_height(clip.skeleton))
        << file;
  }
}

// At the keys the nodes' transforms are the clip's own pose: local_quaternion (ASF bone axis
// included) and the position channels replacing the offset's components.
TEST(GltfAnimation, KeyPosesAreTheOriginalPosesAsfIncluded) {
  io::LoadOptions load;
  load.asf = kData / "cmu_asfamc/09-run.asf";
  const motion::Clip clip = io::load_clip(kData / "cmu_asfamc/09_06-run.amc", load);
  std::vector<int> keys;
  for (int t = 0; t < clip.frames(); ++t) keys.push_back(t);
  const gltf::Animation animation = gltf::key_animation(clip, keys, 0);
  EXPECT_LT(
      max_difference(gltf::played_positions(clip.skeleton, animation, clip.frames()), motion::forward_kinematics(clip)),
      1e-9 * motion::skeleton_height(clip.skeleton));
  // Every key's quaternion on the previous key's side.
  for (const gltf::JointTrack& track : animation.tracks)
    for (std::size_t i = 1; i < track.rotations.size(); ++i)
      EXPECT_GE(track.rotations[i].dot(track.rotations[i - 1]), 0.0);
  const gltf::PlaybackError e = gltf::playback_error(clip, animation);
  EXPECT_LT(e.max, 1e-9);
}

TEST(GltfWriter, NamesAreMadeUniqueAndValidUtf8) {
  motion::Skeleton s = testing::make_skeleton({{"Hips", ""},
                                               {"Left Arm", "Hips", 1, 0, 0},
                                               {"Left Arm", "Hips", -1, 0, 0},
                                               {std::string("Bad\xff\xfe", 5), "Hips", 0, 1, 0},
                                               {"", "Hips", 0, -1, 0},
                                               {"Left Arm_2", "Hips", 0, 0, 1}});
  const std::vector<std::string> names = gltf::node_names(s);
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(names[0], "Hips");
  EXPECT_EQ(names[1], "Left Arm");
  EXPECT_EQ(names[2], "Left Arm_3");  // "Left Arm_2" is a kept name of joint 5
  EXPECT_EQ(names[3], "Bad\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(names[4], "joint4");
  EXPECT_EQ(names[5], "Left Arm_2");
  const auto renamed = gltf::renamed_nodes(s);
  ASSERT_EQ(renamed.size(), 3u);
  EXPECT_EQ(renamed[0].joint, 2);
  EXPECT_EQ(renamed[1].joint, 3);
  EXPECT_EQ(renamed[2].joint, 4);
  // The writer's JSON accepts them (a name that is not UTF-8 would make it throw).
  motion::Clip clip;
  clip.skeleton = s;
  clip.values = motion::ChannelMatrix::Zero(3, s.channel_count());
  const tinygltf::Model model = load_glb(gltf::glb_bytes(s, gltf::key_animation(clip, {0, 2}, 0)));
  EXPECT_EQ(model.nodes[3].name, names[3]);
}

// CUBICSPLINE: glTF's Hermite between keys, hand-computed, and the (in, value, out) triplets.
TEST(GltfAnimation, CubicSplinePlaysGltfsHermiteAndStoresTriplets) {
  motion::Clip clip;
  clip.skeleton = testing::make_skeleton({{"root", ""}, {"tip", "root", 0, 1, 0, true}});
  clip.frame_time = 0.1;
  clip.values = motion::ChannelMatrix::Zero(11, clip.skeleton.channel_count());
  clip.values(10, 0) = 1.0;  // x goes 0 → 1 over 1 s
  gltf::Animation a = gltf::key_animation(clip, {0, 10}, 0, gltf::Sampling::CubicSpline);
  ASSERT_EQ(a.tracks.size(), 1u);
  gltf::JointTrack& root = a.tracks.front();
  root.translation_out[0] = {2.0, 0.0, 0.0};  // leaves key 0 at 2 units/s
  root.translation_in[1] = {0.0, -4.0, 0.0};  // arrives at key 1 moving down at 4 units/s
  std::vector<Eigen::Quaterniond> r;
  std::vector<Eigen::Vector3d> t;
  gltf::play(clip.skeleton, a, 5, r, t);
  // s = 0.5, span 1 s: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125.
  EXPECT_NEAR(t[0].x(), 0.125 * 2.0 + 0.5 * 1.0, 1e-12);
  EXPECT_NEAR(t[0].y(), -0.125 * -4.0, 1e-12);
  gltf::play(clip.skeleton, a, 2, r, t);  // s = 0.2: h10 = 0.128, h01 = 0.104, h11 = -0.032
  EXPECT_NEAR(t[0].x(), 0.128 * 2.0 + 0.104, 1e-12);
  EXPECT_NEAR(t[0].y(), -0.032 * -4.0, 1e-12);
  EXPECT_NEAR(r[0].norm(), 1.0, 1e-12);

  const tinygltf::Model model = load_glb(gltf::glb_bytes(clip.skeleton, a));
  for (const tinygltf::AnimationSampler& s : model.animations.at(0).samplers) {
    EXPECT_EQ(s.interpolation, "CUBICSPLINE");
    EXPECT_EQ(model.accessors[static_cast<std::size_t>(s.output)].count, 6u);  // 2 keys × (in, value, out)
  }
  const std::vector<float> translation = floats(model, model.animations[0].samplers.back().output);
  const std::vector<float> expected{0, 0, 0, 0, 0, 0, 2, 0, 0, 0, -4, 0, 1, 0, 0, 0, 0, 0};
  EXPECT_EQ(translation, expected);

  root.translation_in.pop_back();  // a missing tangent is an error, not a guess
  EXPECT_THROW(gltf::glb_bytes(clip.skeleton, a), std::invalid_argument);
}

TEST(GltfAnimation, ASkeletonWithNoChannelIsAnError) {
  motion::Clip clip;
  motion::Joint root;
  root.name = "root";
  clip.skeleton.joints.push_back(root);
  clip.values = motion::ChannelMatrix::Zero(4, 0);
  clip.source = "still.bvh";
  try {
    gltf::key_animation(clip, {0, 3}, 0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("still.bvh: no joint has a channel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mocapkf
