#pragma once
// Hand-built skeletons and clips shared by the features and selectors tests.
#include <cmath>
#include <string>
#include <vector>

#include "motion/clip.hpp"
#include "motion/skeleton.hpp"

namespace mocapkf::testing {

struct JointSpec {
  std::string name;
  std::string parent;  // "" for the root
  double x = 0, y = 0, z = 0;
  bool end_site = false;
};

// Joints in the given order (parents first); the root gets 3 positions + ZXY rotations, every
// other joint ZXY rotations, end sites nothing.
inline motion::Skeleton make_skeleton(const std::vector<JointSpec>& specs) {
  using CK = motion::ChannelKind;
  motion::Skeleton s;
  for (const JointSpec& spec : specs) {
    motion::Joint j;
    j.name = spec.name;
    j.parent = spec.parent.empty() ? -1 : s.find(spec.parent);
    j.offset = {spec.x, spec.y, spec.z};
    j.end_site = spec.end_site;
    if (!spec.end_site) {
      if (j.parent < 0) j.channels = {CK::Xposition, CK::Yposition, CK::Zposition};
      j.channels.insert(j.channels.end(), {CK::Zrotation, CK::Xrotation, CK::Yrotation});
      for (std::size_t c = 0; c < j.channels.size(); ++c)
        if (motion::is_rotation(j.channels[c])) j.rotation_order.push_back(static_cast<std::uint8_t>(c));
    }
    s.joints.push_back(j);
  }
  s.assign_channel_columns();
  return s;
}

// A reduced CMU-MotionBuilder rig (names as the cgspeed MB release spells them), in cm, Y up:
// hips at 100, legs 2 × 45, spine 10 + 20, neck 15, head 5, head top 15 above the head.
inline std::vector<JointSpec> mb_rig() {
  return {{"Hips", "", 0, 100, 0},
          {"LeftUpLeg", "Hips", 10, 0, 0},
          {"LeftLeg", "LeftUpLeg", 0, -45, 0},
          {"LeftFoot", "LeftLeg", 0, -45, 0},
          {"LeftToeBase", "LeftFoot", 0, 0, 10},
          {"LeftToeBase_End", "LeftToeBase", 0, 0, 5, true},
          {"RightUpLeg", "Hips", -10, 0, 0},
          {"RightLeg", "RightUpLeg", 0, -45, 0},
          {"RightFoot", "RightLeg", 0, -45, 0},
          {"RightToeBase", "RightFoot", 0, 0, 10},
          {"RightToeBase_End", "RightToeBase", 0, 0, 5, true},
          {"Spine", "Hips", 0, 10, 0},
          {"Spine1", "Spine", 0, 20, 0},
          {"Neck", "Spine1", 0, 15, 0},
          {"Head", "Neck", 0, 5, 0},
          {"Head_End", "Head", 0, 15, 0, true},
          {"LeftShoulder", "Spine1", 5, 10, 0},
          {"LeftArm", "LeftShoulder", 10, 0, 0},
          {"LeftForeArm", "LeftArm", 25, 0, 0},
          {"LeftHand", "LeftForeArm", 25, 0, 0},
          {"LeftHand_End", "LeftHand", 5, 0, 0, true},
          {"RightShoulder", "Spine1", -5, 10, 0},
          {"RightArm", "RightShoulder", -10, 0, 0},
          {"RightForeArm", "RightArm", -25, 0, 0},
          {"RightHand", "RightForeArm", -25, 0, 0},
          {"RightHand_End", "RightHand", -5, 0, 0, true}};
}

// The MB rig with the left knee bending θ(t) = 45° · (1 − cos(2πt / period)) / 2 about X:
// straight at t = 0, period, 2·period ..., most bent half a period later.
inline motion::Clip knee_bend_clip(int frames, int period, double fps = 120.0) {
  motion::Clip clip;
  clip.skeleton = make_skeleton(mb_rig());
  clip.frame_time = 1.0 / fps;
  clip.values = motion::ChannelMatrix::Zero(frames, clip.skeleton.channel_count());
  const motion::Joint& knee = clip.skeleton.joints[static_cast<std::size_t>(clip.skeleton.find("LeftLeg"))];
  for (int t = 0; t < frames; ++t) {
    clip.values(t, 1) = 100.0;  // Hips Yposition
    clip.values(t, knee.first_channel + 1) = 45.0 * (1.0 - std::cos(2.0 * 3.14159265358979323846 * t / period)) / 2.0;
  }
  return clip;
}

}  // namespace mocapkf::testing
